#include "app/viewer/surgeon_overlay.hpp"

#include <cmath>
#include <cstdio>

namespace ts::viewer {
namespace {

constexpr float kTextPx = 14.0f;
constexpr float kMarkerLineWidthPx = 2.0f;
const glm::vec4 kMarkerColour{0.3f, 1.0f, 0.4f, 0.9f};
const glm::vec4 kStatusColour{0.85f, 0.85f, 0.85f, 0.9f};
const glm::vec4 kWarningColour{1.0f, 0.75f, 0.2f, 1.0f};

std::string fixed(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

void drawToolMarkers(gfx::Overlay& overlay, const std::vector<vision::ToolState>& states) {
  for (const vision::ToolState& s : states) {
    if (!s.trusted()) continue;  // an untrusted pose is not shown
    const glm::dvec2 at(s.pixel.x(), s.pixel.y());
    const double r = std::max(6.0, 0.6 * s.breadthPx);
    overlay.arc(at, r, 0.0, 360.0, kMarkerLineWidthPx, kMarkerColour);
    const std::string label = s.tool + " " + fixed(s.positionMm.z(), 1) + " mm";
    overlay.text(label, glm::vec2(static_cast<float>(at.x + r + 4), static_cast<float>(at.y - r)), kTextPx,
                 kMarkerColour);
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
