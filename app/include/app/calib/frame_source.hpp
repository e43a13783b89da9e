#pragma once
// The IMAGES argument of `toolsight calibrate`: image files, directories (their
// image files, sorted by name) and video files, in the order given. Frames are
// streamed to a sink, never all held at once.
#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace ts::calib {

// name: the file name, or "clip.mp4#12" for frame 12 of a video. Returning an
// error from the sink stops the walk with that error.
using FrameSink = std::function<Status(const std::string& name, const cv::Mat& image)>;

// `videoEvery`: keep every n-th frame of a video (n >= 1). An unreadable file,
// a missing path, a directory without images or a video without frames is an
// error naming it.
Status forEachInputFrame(const std::vector<std::string>& inputs, int videoEvery, const FrameSink& sink);

}  // namespace ts::calib
