#pragma once
// What the trials and the ordinary-motion run of `report menus` share: the
// camera, the script frame, the tools and a scan library.
#include <string>
#include <vector>

#include "app/camera/camera_model.hpp"
#include "app/interaction/ring_layout.hpp"
#include "app/interaction/scan_navigator.hpp"
#include "app/report/menu_timing.hpp"
#include "app/sim/motion_script.hpp"
#include "app/vision/tool_spec.hpp"

namespace ts::report {

// camera::defaultCamera at the study's size with the simulator's default FOV circle.
camera::CameraModel studyCamera(const MenuTimingOptions& options);
interaction::FovCircle studyFov(const camera::CameraModel& camera);
// The grasper and the scissors (gestureTools()).
const std::vector<vision::ToolSpec>& studyTools();
// A script of both tools (no keyframes yet) at the study's size, rate and noise.
sim::MotionScript studyScript(const MenuTimingOptions& options, std::uint32_t seed, double durationS);

// Every scan category holds one entry: activating a category opens it.
struct OneScanEach final : interaction::ScanNavigator {
  [[nodiscard]] std::size_t count(const std::string&) const override { return 1; }
  Result<std::string> open(const std::string& category, std::size_t) override {
    return "simulated " + category;
  }
  void close() override {}
};

}  // namespace ts::report
