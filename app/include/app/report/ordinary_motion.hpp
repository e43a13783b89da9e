#pragma once
// Ordinary two-handed surgical motion between gestures and menu use (issue 13
// §2 and §4, docs/MENUS.md): the grasper and the scissors enter from fixed
// trocars, left and right above the view, their tips wandering smoothly (two
// slow sinusoids per axis) about a point of the view, jaws opening and
// closing. `report gestures` counts the cross detections over it, `report
// menus` the accidental activations of each menu system. A pure function of
// the seed.
#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "app/sim/motion_script.hpp"

namespace ts::report {

// One tool's tip: centre + amplitude · (sin(2π f₁ t + φ₁) + sin(2π f₂ t + φ₂)) / 2 per axis.
struct Wander {
  Eigen::Vector3d centre{0, 0, 75};       // mm, camera frame
  Eigen::Vector3d amplitude{14, 12, 15};  // mm per axis
  std::array<Eigen::Vector3d, 2> hz, phase;
  double jawHz = 0.2, jawPhase = 0;  // jaw opening: maxJawDeg · max(0, sin(2π jawHz t + jawPhase))
};

struct OrdinaryMotionParams {
  Eigen::Vector3d grasperCentre{-12, 4, 75}, scissorsCentre{12, 4, 75};        // mm
  Eigen::Vector3d grasperEntry{-120, -70, -30}, scissorsEntry{120, -70, -30};  // trocars, mm
  double amplitudeScale = 1.0;            // × Wander's default amplitude (1: the gesture report's script)
  double minHz = 0.02, maxHz = 0.17;      // the tip's sinusoids
  double minJawHz = 0.1, maxJawHz = 0.4;  // the jaws' cycle
  double maxJawDeg = 50;
};

struct OrdinaryMotion {
  OrdinaryMotionParams params;
  Wander grasper, scissors;

  // Both wanders drawn from std::mt19937(seed), the grasper's first.
  static OrdinaryMotion draw(std::uint32_t seed, const OrdinaryMotionParams& params = {});
  [[nodiscard]] sim::Keyframe grasperAt(double tS) const;
  [[nodiscard]] sim::Keyframe scissorsAt(double tS) const;
};

}  // namespace ts::report
