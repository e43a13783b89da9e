#pragma once
// `toolsight report menus` (issue 13 §4, thesis §4.4 tables 4.2-4.4,
// docs/MENUS.md "Timing study"): simulated operator trials of the three menu
// systems — gesture mode (cross, then a region), the ring menu with dwell and
// with the handle switch — rendered by the simulator, tracked by the real
// ToolTracker and fed, as FrameInput, to the real menus in lock-step.
//  - Per subject (seed) and system, `trials` rounds over the four main items
//    (MRI, CT, X-Ray, Exit) in a shuffled order. A trial starts at "Go"
//    (t = 0) with the tools at rest in a random pose; the operator
//    (simulated_operator.hpp) reacts, reaches, corrects when the screen does
//    not show the target highlighted after the reach, presses the switch when
//    it does (switch mode), and for gesture mode forms the cross (the gesture
//    generator's pose), waits for the augmented view, then points the grasper
//    into the region. The trial ends on the first activation or at the timeout.
//  - Times: from "Go" to the activation (the thesis's measure), and from the
//    session report's trial (parseSessionEvents on the trial's event log): the
//    tip entering the sector to the activation (ring), the cross recognised to
//    the region selected (gesture).
//  - Accidental activations: the ordinary two-handed motion script
//    (ordinary_motion.hpp) tracked at the study's frame rate and fed to all
//    three systems at once; no switch press is part of ordinary motion.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "app/interaction/menu_config.hpp"
#include "app/report/ordinary_motion.hpp"
#include "app/report/simulated_operator.hpp"
#include "app/sim/motion_script.hpp"
#include "core/result.hpp"
#include "engine/context_fwd.hpp"

namespace ts::report {

struct MenuTimingOptions {
  int subjects = 6, trials = 6;   // thesis: six subjects, six trials; each trial here covers the 4 targets
  int width = 320, height = 240;  // frames (the camera: camera::defaultCamera)
  double fps = 30;
  std::uint32_t seed = 1;  // subject k's operator, poses and sensor noise use seed + k
  std::vector<interaction::MenuMode> systems{interaction::MenuMode::Gesture, interaction::MenuMode::Dwell,
                                             interaction::MenuMode::Switch};
  double ringTimeoutS = 10, gestureTimeoutS = 15;  // a trial without activation by then fails
  double ringAimFrac = 0.92;  // aim point on the sector's mid angle, × FOV radius (band middle)
  // Ring trials: the grasper's trocar, per target, at this azimuth from the target's (image
  // convention, clockwise), this far from the optical axis and at this depth (mm). The tracker
  // measures a tool only with its jaws and some shaft inside the FOV, so the tool cannot point at
  // the border it touches: it enters from the target's side.
  double ringTrocarOffsetDeg = 0;
  double ringTrocarLateralMm = 120, ringTrocarDepthMm = -30;
  double regionAimFrac = 0.6;         // gesture: aim point in the region, × FOV radius
  double crossWidthFrac = 0.10;       // Fitts width of each tool's reach to the cross pose, × FOV radius
  double ordinaryS = 60;              // length of the ordinary-motion script (0: skip it)
  OrdinaryMotionParams ordinary;      // amplitudeScale 1: the gesture report's script
  std::uint32_t ordinarySeed = 1014;  // report gestures' default held-out seed + 1: the same script
  double noiseSigma = 2.0;            // sensor noise, levels of 255
  int supersample = sim::SceneOptions{}.supersample;  // render n x n per pixel (anti-aliasing)
  OperatorParams operatorModel;
  // One subject, one trial over the 4 targets, dwell and switch, 10 s of ordinary motion.
  static MenuTimingOptions quick();
};

struct TimingTrial {
  interaction::MenuMode system = interaction::MenuMode::Dwell;
  int subject = 0, trial = 0;
  std::string target;
  std::string activated;    // the item or region activated first ("" on timeout)
  double activationS = 0;   // from "Go" to the activation (or the timeout)
  double fromEnteredS = 0;  // ring: from entering the sector; gesture: from the cross recognised
  bool hasFromEntered = false;
  double reactionS = 0;  // the operator's latency to the first reach
  int corrections = 0;   // corrective sub-movements
  int presses = 0;       // switch mode: presses of button 1
  int frames = 0;        // rendered and tracked
  [[nodiscard]] bool correct() const { return !activated.empty() && activated == target; }
};

struct AccidentalTally {
  double seconds = 0;
  int frames = 0;
  int grasperTrusted = 0;  // frames with the grasper trusted
  int inRingBand = 0;      // frames with its trusted tip in the ring's band
  int dwellActivations = 0, switchActivations = 0;
  int crossGestures = 0, regionSelections = 0;
};

struct MenuTimingReport {
  MenuTimingOptions options;
  std::vector<TimingTrial> trials;
  AccidentalTally ordinary;
};

// Thesis §4.4: mean time from "Go" to the activation.
constexpr double kThesisGestureS = 7.6, kThesisDwellS = 3.29, kThesisSwitchS = 2.88;
double thesisMeanS(interaction::MenuMode system);

// One subject's trials of one system (subject k: seed + k); onTrial gets each trial's frame count.
Result<std::vector<TimingTrial>> runSubjectTrials(const gfx::Context& ctx, const MenuTimingOptions& options,
                                                  interaction::MenuMode system, int subject,
                                                  const std::function<void(int frames)>& onTrial = {});
// The ordinary-motion script fed to the three systems.
Result<AccidentalTally> runOrdinaryMotion(const gfx::Context& ctx, const MenuTimingOptions& options);

Result<MenuTimingReport> runMenuTiming(const gfx::Context& ctx, const MenuTimingOptions& options);
std::string formatMenuTimingReport(const MenuTimingReport& report);

}  // namespace ts::report
