#pragma once
// What the viewer reads from: a frame source plus what only some sources know
// — their own camera and their own switch stream (the simulator's scripted
// presses). Plain sources open through app/frames; a scheme such as "sim:" is
// opened by an opener registered by the binary, so the viewer library does not
// link the simulator.
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "app/camera/camera_model.hpp"
#include "app/frames/frame_source.hpp"
#include "app/interaction/frame_input.hpp"
#include "app/viewer/viewer_config.hpp"

namespace ts::viewer {

struct ViewerSource {
  std::shared_ptr<void>
      owner;  // keeps whatever the source needs alive (the simulator and its GPU context); destroyed last
  std::unique_ptr<frames::FrameSource> frames;
  std::optional<camera::CameraModel> camera;  // the source's own camera (sim:), used without --calibration
  // The source's own switch stream at a stream time (s); empty: none.
  std::function<interaction::SwitchState(double tS)> switchAt;
  // What session_started names as the source when it is not the spec (a replay: the recorded session's).
  std::string loggedSource;
};

// Opens a source whose spec starts with the scheme.
using SourceOpener = std::function<Result<ViewerSource>(const std::string& spec, const ViewerConfig& config)>;
void registerSourceScheme(const std::string& scheme, SourceOpener opener);

// The scheme's opener, else app/frames (files, directories, cameras, gst:).
Result<ViewerSource> openViewerSource(const std::string& spec, const ViewerConfig& config);

}  // namespace ts::viewer
