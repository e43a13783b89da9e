#pragma once
// What the surgeon view draws on top of the video, besides the interaction's
// own drawings: the tracked tools' markers, the status line, the key help and
// the "NO VIDEO SIGNAL" notice. Pure functions of their inputs, so a lock-step
// session draws the same pixels every run.
#include <string>
#include <vector>

#include "app/vision/tool_spec.hpp"
#include "app/vision/tool_state.hpp"
#include "engine/overlay.hpp"

namespace ts::viewer {

struct StatusLine {
  double streamFps = 0;                 // from the frame stamps
  double latencyMs = -1;                // added latency of the last frame; < 0: not shown (lock-step)
  std::vector<std::string> toolStates;  // e.g. "grasper ok", "scissors lost"
  bool button1 = false, button2 = false, switchLinkOk = true;
  std::string mode;  // "menu: dwell", "contour", "cube"
  std::vector<std::string> warnings;
};

// A ring and a label "name 63.2 mm" at each trusted tool's marker; nothing for a lost or untrusted one.
void drawToolMarkers(gfx::Overlay& overlay, const std::vector<vision::ToolState>& states);
// One discreet line along the bottom edge.
void drawStatusLine(gfx::Overlay& overlay, const StatusLine& status, int width, int height);
void drawNoSignal(gfx::Overlay& overlay, int width, int height);
// The keys, one per line, top left.
void drawKeyHelp(gfx::Overlay& overlay, const std::vector<std::string>& lines);
// The status line's text (tests read it).
std::string statusText(const StatusLine& status);

}  // namespace ts::viewer
