#pragma once
// `toolsight view`: the live augmented feed. The frame source is captured,
// the tools tracked (on the tracking thread, or in order in lock-step), and
// the surgeon view composited every frame on the very frame the tools were
// measured on; the scan view is drawn as a second output. Headless, both go
// to video files. docs/VIEWER.md.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "app/viewer/stage_stats.hpp"
#include "app/viewer/viewer_config.hpp"
#include "core/result.hpp"

namespace ts::viewer {

struct SessionSummary {
  std::int64_t frames = 0;   // frames shown
  double streamSeconds = 0;  // stream time of the last frame shown
  StageStats stats;
  std::map<std::string, int> eventsByType;
  std::vector<std::string> outputs;      // files written (headless)
  bool deviceLost = false;               // the GPU was lost: the CLI exits with status 4
  std::uint32_t validationMessages = 0;  // Vulkan validation messages (tests fail on any)
};

class ViewerSession {
 public:
  static Result<std::unique_ptr<ViewerSession>> create(const ViewerConfig& config);
  ~ViewerSession();
  ViewerSession(const ViewerSession&) = delete;
  ViewerSession& operator=(const ViewerSession&) = delete;

  // Runs to the end of the source, --frames, or Esc / the window closed.
  Result<SessionSummary> run();

 private:
  ViewerSession() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ts::viewer
