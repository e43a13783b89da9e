#pragma once
// Lossless video through OpenCV's FFmpeg backend: FFV1 in Matroska, used where
// frames must come back bit-exactly (`view --record`, `sim --codec lossless`).
// Not every FFmpeg build writes FFV1, and one that does may convert the pixel
// format on the way, so a writer first probes this one (else PNG frames).
#include <filesystem>
#include <opencv2/videoio.hpp>

namespace ts::frames {

// FFV1's fourcc, for cv::VideoWriter::open(file.mkv, cv::CAP_FFMPEG, ffv1Fourcc(), ...).
int ffv1Fourcc();

// True when this OpenCV's FFmpeg backend writes FFV1 in MKV and reads it back
// bit-exactly (a two-frame probe written in `scratch` and removed).
bool ffv1IsLossless(const std::filesystem::path& scratch);

// Opens `writer` for FFV1 in MKV at `file` (its name should end in .mkv).
bool openFfv1Writer(cv::VideoWriter& writer, const std::filesystem::path& file, double fps,
                    const cv::Size& size);

}  // namespace ts::frames
