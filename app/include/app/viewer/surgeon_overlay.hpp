#pragma once
// What the surgeon view draws on top of the video, besides the interaction's
// own drawings: the tracked tools' markers, the status line, the key help and
// the "NO VIDEO SIGNAL" notice. Pure functions of their inputs, so a lock-step
// session draws the same pixels every run.
#include <string>
#include <vector>

#include "app/camera/camera_model.hpp"
#include "app/vision/tool_spec.hpp"
#include "app/vision/tool_state.hpp"
#include "engine/overlay.hpp"

namespace ts::viewer {

// Text size of the status line, the tool labels, the key help and NO VIDEO SIGNAL (px).
inline constexpr float kSurgeonTextPx = 14.0f;

struct StatusLine {
  double streamFps = 0;                 // from the frame stamps
  double latencyMs = -1;                // added latency of the last frame; < 0: not shown (lock-step)
  std::vector<std::string> toolStates;  // e.g. "grasper ok", "scissors lost"
  bool button1 = false, button2 = false, switchLinkOk = true;
  std::string mode;  // "menu: dwell", "contour", "cube"
  std::vector<std::string> warnings;
};

// What drawToolMarkers adds to the ring and the "name 63.2 mm" label. The
// default (the surgeon view) adds nothing; `track --overlay` sets all of it.
struct ToolMarkerStyle {
  // Set: each drawn tool's shaft centre line, from the marker towards the entry
  // (ToolState::axis), shaftLengthMm long, projected with this camera
  // (distortion included: the video is drawn as captured).
  const camera::CameraModel* shaftCamera = nullptr;
  double shaftLengthMm = 40;
  bool confidence = false;  // the label ends in "c 0.93" (ToolState::confidence)
  // Also draw the states that are visible but not trusted (a prediction, a
  // partial or occluded marker), in the doubt colour, their flags in the label.
  bool untrusted = false;
};

// The colour of a trusted tool's ring, label and shaft line (RGBA, straight alpha).
inline const glm::vec4 kToolMarkerColour{0.3f, 1.0f, 0.4f, 0.9f};
// The colour of an untrusted one's, where ToolMarkerStyle::untrusted draws them.
inline const glm::vec4 kToolDoubtColour{1.0f, 0.55f, 0.1f, 0.9f};

// A ring and a label "name 63.2 mm" at each trusted tool's marker (ring radius
// max(6 px, 0.6 breadth)); nothing for a lost or untrusted one unless `style` says so.
void drawToolMarkers(gfx::Overlay& overlay, const std::vector<vision::ToolState>& states,
                     const ToolMarkerStyle& style = {});
// One discreet line along the bottom edge.
void drawStatusLine(gfx::Overlay& overlay, const StatusLine& status, int width, int height);
void drawNoSignal(gfx::Overlay& overlay, int width, int height);
// The keys, one per line, top left.
void drawKeyHelp(gfx::Overlay& overlay, const std::vector<std::string>& lines);
// The status line's text (tests read it).
std::string statusText(const StatusLine& status);

}  // namespace ts::viewer
