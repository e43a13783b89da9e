#pragma once
// Shared by the menu tests: a 200 px FOV at (320, 240), 30 fps frame stamps,
// a grasper (the pointer) and scissors, and a ScanNavigator over fixed lists.
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "app/interaction/frame_input.hpp"
#include "app/interaction/ring_layout.hpp"
#include "app/interaction/scan_navigator.hpp"

namespace ts::interaction::test {

inline const FovCircle kFov{Eigen::Vector2d(320, 240), 200};
// Default band 0.88-0.96 of 200 px: 176-192 px; its middle:
inline constexpr double kBandMidPx = 184;
inline constexpr double kFps = 30;

inline double frameS(int k) { return k / kFps; }

// Independent of the code under test: image convention, 0° right, 90° down.
inline Eigen::Vector2d at(double deg, double r) {
  const double a = deg * std::numbers::pi / 180.0;
  return kFov.centre + r * Eigen::Vector2d(std::cos(a), std::sin(a));
}

inline ToolSample grasperAt(const Eigen::Vector2d& tip, Eigen::Vector2d shaftDir = {0, 0}) {
  return ToolSample{"left", "grasper", true, tip, {0, 0, 0}, shaftDir};
}
inline ToolSample scissorsAt(const Eigen::Vector2d& tip, Eigen::Vector2d shaftDir = {0, 0}) {
  return ToolSample{"right", "scissors", true, tip, {0, 0, 0}, shaftDir};
}

inline FrameInput frame(double tS, std::vector<ToolSample> tools, bool button1 = false, bool linkOk = true) {
  FrameInput f;
  f.tS = tS;
  f.tools = std::move(tools);
  f.buttons.button1 = button1;
  f.buttons.linkOk = linkOk;
  return f;
}
inline FrameInput tipFrame(double tS, std::optional<Eigen::Vector2d> tip, bool button1 = false) {
  if (!tip) return frame(tS, {}, button1);
  return frame(tS, {grasperAt(*tip)}, button1);
}

// Entries per category: a description, or an error reason for an unreadable one.
class FakeNavigator final : public ScanNavigator {
 public:
  struct Entry {
    std::string description;
    bool readable = true;
  };
  std::map<std::string, std::vector<Entry>> entries;
  std::vector<std::string> calls;  // "open CT 1", "close"

  std::size_t count(const std::string& category) const override {
    auto it = entries.find(category);
    return it == entries.end() ? 0 : it->second.size();
  }
  Result<std::string> open(const std::string& category, std::size_t index) override {
    calls.push_back("open " + category + " " + std::to_string(index));
    const Entry& e = entries.at(category).at(index);
    if (!e.readable) return makeError(e.description + ": cannot be read");
    return e.description;
  }
  void close() override { calls.push_back("close"); }
};

// Runs frames k0..k1 inclusive through stepFrame(k) -> EventList; the non-empty results keyed by k.
template <typename StepFrame>
std::map<int, EventList> eventsByFrame(int k0, int k1, StepFrame&& stepFrame) {
  std::map<int, EventList> out;
  for (int k = k0; k <= k1; ++k) {
    EventList e = stepFrame(k);
    if (!e.empty()) out[k] = std::move(e);
  }
  return out;
}

inline std::vector<std::string> types(const EventList& events) {
  std::vector<std::string> out;
  for (const Event& e : events) out.push_back(e.type);
  return out;
}

}  // namespace ts::interaction::test
