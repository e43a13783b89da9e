#include "app/viewer/surgeon_overlay.hpp"

#include <cmath>
#include <cstdio>

namespace ts::viewer {
namespace {

constexpr float kTextPx = kSurgeonTextPx;
constexpr float kMarkerLineWidthPx = 2.0f;
constexpr double kMarkerMinRadiusPx = 6.0, kMarkerRadiusPerBreadth = 0.6;
constexpr int kShaftSegments = 8;         // the projected shaft bends under distortion
constexpr double kShaftNearestZMm = 1.0;  // shaft points nearer the camera are not projected
const glm::vec4 kStatusColour{0.85f, 0.85f, 0.85f, 0.9f};
const glm::vec4 kWarningColour{1.0f, 0.75f, 0.2f, 1.0f};

std::string fixed(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

// The shaft's centre line from the marker towards the entry, in pixels, up to
// the first point too near the camera.
std::vector<glm::dvec2> shaftLine(const vision::ToolState& s, const camera::CameraModel& camera,
                                  double lengthMm) {
  std::vector<glm::dvec2> px;
  for (int i = 0; i <= kShaftSegments; ++i) {
    const Eigen::Vector3d p = s.positionMm + s.axis * (lengthMm * i / kShaftSegments);
    if (p.z() < kShaftNearestZMm) break;
    const Eigen::Vector2d q = camera.project(p);
    px.emplace_back(q.x(), q.y());
  }
  return px;
}

void drawToolMarkers(gfx::Overlay& overlay, const std::vector<vision::ToolState>& states,
                     const ToolMarkerStyle& style) {
  for (const vision::ToolState& s : states) {
    const bool trusted = s.trusted();
    if (!trusted && !(style.untrusted && s.visible)) continue;  // an untrusted pose is not shown
    const glm::vec4 colour = trusted ? kToolMarkerColour : kToolDoubtColour;
    const glm::dvec2 at(s.pixel.x(), s.pixel.y());
    const double r = std::max(kMarkerMinRadiusPx, kMarkerRadiusPerBreadth * s.breadthPx);
    overlay.arc(at, r, 0.0, 360.0, kMarkerLineWidthPx, colour);
    if (style.shaftCamera && s.axis.squaredNorm() > 0) {
      const std::vector<glm::dvec2> line = shaftLine(s, *style.shaftCamera, style.shaftLengthMm);
      if (line.size() > 1) overlay.polyline(line, false, kMarkerLineWidthPx, colour);
    }
    std::string label = s.tool + " " + fixed(s.positionMm.z(), 1) + " mm";
    if (style.confidence) label += " c " + fixed(s.confidence, 2);
    if (!trusted) label += " " + vision::flagNames(s.flags);
    overlay.text(label, glm::vec2(static_cast<float>(at.x + r + 4), static_cast<float>(at.y - r)), kTextPx,
                 colour);
  }
}

std::string statusText(const StatusLine& s) {
  std::string t = fixed(s.streamFps, 1) + " fps";
  if (s.latencyMs >= 0) t += " | +" + fixed(s.latencyMs, 0) + " ms";
  for (const std::string& tool : s.toolStates) t += " | " + tool;
  t += " | switch ";
  if (!s.switchLinkOk)
    t += "LINK LOST";
  else
    t += std::string(s.button1 ? "1" : "-") + (s.button2 ? "2" : "-");
  if (!s.mode.empty()) t += " | " + s.mode;
  return t;
}

void drawStatusLine(gfx::Overlay& overlay, const StatusLine& status, int width, int height) {
  (void)width;
  const float y = static_cast<float>(height) - 8.0f;
  overlay.text(statusText(status), glm::vec2(8.0f, y), kTextPx, kStatusColour);
  float wy = y - kTextPx - 4.0f;
  for (const std::string& w : status.warnings) {
    overlay.text(w, glm::vec2(8.0f, wy), kTextPx, kWarningColour);
    wy -= kTextPx + 4.0f;
  }
}

void drawNoSignal(gfx::Overlay& overlay, int width, int height) {
  const std::vector<glm::dvec2> shade = {{0, 0}, {width, 0}, {width, height}, {0, height}};
  overlay.polygon(shade, glm::vec4(0.2f, 0.2f, 0.2f, 0.6f));
  overlay.text("NO VIDEO SIGNAL",
               glm::vec2(static_cast<float>(width) / 2.0f - 80.0f, static_cast<float>(height) / 2.0f), 22.0f,
               kWarningColour);
}

void drawKeyHelp(gfx::Overlay& overlay, const std::vector<std::string>& lines) {
  float y = 24.0f;
  for (const std::string& l : lines) {
    overlay.text(l, glm::vec2(12.0f, y), kTextPx, kStatusColour);
    y += kTextPx + 4.0f;
  }
}

}  // namespace ts::viewer
