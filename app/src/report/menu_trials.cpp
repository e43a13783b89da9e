// The trials of `report menus`: plans per trial, then the lock-step loop
// simulator -> tracker -> menu with the operator reacting to what the menu shows.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <random>

#include "app/interaction/menu.hpp"
#include "app/report/gesture_experiment.hpp"
#include "app/report/session_report.hpp"
#include "app/sim/simulator.hpp"
#include "app/tracked/tracked_input.hpp"
#include "app/vision/tool_tracker.hpp"
#include "menu_study.hpp"

namespace ts::report {

namespace {

using interaction::kTimeEpsilonS;
using interaction::MenuMode;
using interaction::ToolGesture;

// A trial's movements, each in its own slot of the script: the first reach
// and up to two follow-ups (ring: a correction; gesture: the region reach and
// its correction). A follow-up starts from where the previous one ends, so its
// keyframes are known before the trial; only when it starts is decided online.
constexpr int kSlotsPerTrial = 3;
constexpr double kSlotMarginS = 1.0;  // between slots (never rendered)
// Effective-width convention: endpoints scatter with σ = W / 4.133 (96 % inside W).
constexpr double kEffectiveWidthSigmas = 4.133;
constexpr int kButtonLatencies = 16;  // pre-drawn switch latencies per trial
// The cross is formed with the grasper's tip well inside the central disc: a tip already in a
// region when the augmented view appears would select it before the operator could move.
constexpr double kCrossTipInDiscFrac = 0.8;
constexpr int kCrossPoseTries = 200;

struct Slot {
  std::array<Reach, 2> reach;  // grasper, scissors
  double onsetS = 0;           // after the slot starts
  [[nodiscard]] double endS() const { return onsetS + std::max(reach[0].durationS, reach[1].durationS); }
};

struct TrialPlan {
  std::string target;
  std::size_t targetIndex = 0;
  std::array<Eigen::Vector3d, 2> entry;
  std::array<double, 2> jawDeg{0, 0};
  std::vector<Slot> slots;
  double reactionS = 0;
  std::array<double, 2> feedbackS{0, 0};  // after the first reach / the gesture, after the follow-up
  std::array<double, kButtonLatencies> buttonS{};
};

double gaussian(std::mt19937& rng, double sigma) { return std::normal_distribution<double>(0, sigma)(rng); }

// The point of the ray through px at depth z (mm).
Eigen::Vector3d atDepth(const camera::CameraModel& cam, const Eigen::Vector2d& px, double z) {
  const Eigen::Vector3d r = cam.ray(px);
  return r * (z / r.z());
}

Reach hold(const Eigen::Vector3d& at) { return Reach{at, at, 0.0}; }

class TrialPlanner {
 public:
  TrialPlanner(const MenuTimingOptions& o, const camera::CameraModel& cam, const interaction::FovCircle& fov,
               std::mt19937& rng)
      : o_(o), cam_(cam), fov_(fov), rng_(rng), menu_(interaction::MenuConfig::defaults()) {}

  TrialPlan plan(MenuMode system, std::size_t target) {
    TrialPlan p;
    p.targetIndex = target;
    const OperatorParams& op = o_.operatorModel;
    p.reactionS = drawLatency(op.reactionMedianS, op.reactionLogSigma, rng_);
    for (double& f : p.feedbackS) f = drawLatency(op.feedbackMedianS, op.reactionLogSigma, rng_);
    for (double& b : p.buttonS) b = drawLatency(op.buttonMedianS, op.reactionLogSigma, rng_);
    if (system == MenuMode::Gesture)
      planGesture(p);
    else
      planRing(p);
    return p;
  }

 private:
  Eigen::Vector2d scatter(const Eigen::Vector2d& aim, double widthPx) {
    const double s = widthPx / kEffectiveWidthSigmas;
    return aim + Eigen::Vector2d(gaussian(rng_, s), gaussian(rng_, s));
  }

  // The grasper alone at rest (the gesture generator's lone closed grasper), to the sector's band.
  void planRing(TrialPlan& p) {
    const interaction::SectorRing& ring = menu_.ring.main;
    p.target = ring.items[p.targetIndex].label;
    const GesturePose start = generateGesturePoses(ToolGesture::ClosedGraspers, 1, cam_, ranges_, rng_).at(0);
    const interaction::SectorLayout lay(ring.items.size(), ring.firstCentreDeg,
                                        menu_.ring.bandInnerFrac * fov_.radius,
                                        menu_.ring.bandOuterFrac * fov_.radius);
    const double trocarRad = (lay.centreDeg(p.targetIndex) + o_.ringTrocarOffsetDeg) * std::numbers::pi / 180;
    p.entry = {Eigen::Vector3d(o_.ringTrocarLateralMm * std::cos(trocarRad),
                               o_.ringTrocarLateralMm * std::sin(trocarRad), o_.ringTrocarDepthMm),
               start.scissors.entry};
    const Eigen::Vector2d aim = lay.pointAt(fov_, p.targetIndex, o_.ringAimFrac * fov_.radius);
    const double width = lay.outerR() - lay.innerR();
    const Eigen::Vector2d end = scatter(aim, width);
    const double z = start.grasper.tip.z();
    const Eigen::Vector3d end3 = atDepth(cam_, end, z), aim3 = atDepth(cam_, aim, z);
    const OperatorParams& op = o_.operatorModel;
    const double d0 = (cam_.project(start.grasper.tip) - aim).norm();
    p.slots.push_back(
        {{Reach{start.grasper.tip, end3, fittsDurationS(d0, width, op)}, hold(start.scissors.tip)},
         p.reactionS});
    p.slots.push_back(
        {{Reach{end3, aim3, fittsDurationS((end - aim).norm(), width, op)}, hold(start.scissors.tip)}, 0});
  }

  // Both tools from rest (the generator's no-gesture tips) to its cross pose (their trocars), then the
  // grasper into the region.
  void planGesture(TrialPlan& p) {
    const interaction::SectorRing& regions = menu_.gesture.regions;
    p.target = regions.items[p.targetIndex].label;
    GesturePose cross;
    for (int i = 0; i < kCrossPoseTries; ++i) {
      cross = generateGesturePoses(ToolGesture::Cross, 1, cam_, ranges_, rng_).at(0);
      const double r = (cam_.project(cross.grasper.tip) - fov_.centre).norm();
      if (r <= kCrossTipInDiscFrac * menu_.gesture.centralDiscFrac * fov_.radius) break;
    }
    const GesturePose rest = generateGesturePoses(ToolGesture::None, 1, cam_, ranges_, rng_).at(0);
    p.entry = {cross.grasper.entry, cross.scissors.entry};
    p.jawDeg = {cross.grasper.jawDeg, cross.scissors.jawDeg};
    const OperatorParams& op = o_.operatorModel;
    const double crossWidth = o_.crossWidthFrac * fov_.radius;
    const auto toCross = [&](const sim::Keyframe& from, const sim::Keyframe& to) {
      return Reach{from.tip, to.tip,
                   fittsDurationS((cam_.project(from.tip) - cam_.project(to.tip)).norm(), crossWidth, op)};
    };
    p.slots.push_back(
        {{toCross(rest.grasper, cross.grasper), toCross(rest.scissors, cross.scissors)}, p.reactionS});
    const interaction::SectorLayout lay(regions.items.size(), regions.firstCentreDeg,
                                        menu_.gesture.centralDiscFrac * fov_.radius, fov_.radius);
    const Eigen::Vector2d aim = lay.pointAt(fov_, p.targetIndex, o_.regionAimFrac * fov_.radius);
    const double width = lay.outerR() - lay.innerR();
    const Eigen::Vector2d end = scatter(aim, width);
    const double z = cross.grasper.tip.z();
    const Eigen::Vector3d end3 = atDepth(cam_, end, z), aim3 = atDepth(cam_, aim, z);
    const double d1 = (cam_.project(cross.grasper.tip) - aim).norm();
    p.slots.push_back(
        {{Reach{cross.grasper.tip, end3, fittsDurationS(d1, width, op)}, hold(cross.scissors.tip)}, 0});
    p.slots.push_back(
        {{Reach{end3, aim3, fittsDurationS((end - aim).norm(), width, op)}, hold(cross.scissors.tip)}, 0});
  }

  const MenuTimingOptions& o_;
  const camera::CameraModel& cam_;
  interaction::FovCircle fov_;
  std::mt19937& rng_;
  interaction::MenuConfig menu_;
  GesturePoseRanges ranges_;
};

// What the operator does on the next frames, given what the menu showed on this one.
constexpr double kNever = std::numeric_limits<double>::infinity();
struct OperatorState {
  int slot = 0;
  double slotStartS = 0;  // trial time the active slot started
  int pendingSlot = -1;   // the next slot, starting at pendingAtS
  double pendingAtS = kNever;
  double checkAtS = kNever;  // look whether the target is highlighted
  double pressAtS = kNever;  // switch: button 1 goes down then, for pressHoldS
  int presses = 0;
};

bool targetHighlighted(const interaction::Menu& menu, std::size_t target) {
  const interaction::MenuDraw d = menu.draw();
  return target < d.sectors.size() && d.sectors[target].highlighted;
}

}  // namespace

Result<std::vector<TimingTrial>> runSubjectTrials(const gfx::Context& ctx, const MenuTimingOptions& o,
                                                  MenuMode system, int subject,
                                                  const std::function<void(int frames)>& onTrial) {
  const std::uint32_t seed = o.seed + static_cast<std::uint32_t>(subject);
  std::mt19937 rng(seed);
  const camera::CameraModel cam = studyCamera(o);
  const interaction::FovCircle fov = studyFov(cam);
  const double timeout = system == MenuMode::Gesture ? o.gestureTimeoutS : o.ringTimeoutS;
  const double slotLen = timeout + kSlotMarginS, step = 1.0 / o.fps;
  const OperatorParams& op = o.operatorModel;

  // Plans: `trials` rounds over the targets, each round in a shuffled order.
  interaction::MenuConfig config = interaction::MenuConfig::defaults();
  config.mode = system;
  const std::size_t targets =
      system == MenuMode::Gesture ? config.gesture.regions.items.size() : config.ring.main.items.size();
  TrialPlanner planner(o, cam, fov, rng);
  std::vector<TrialPlan> plans;
  for (int round = 0; round < o.trials; ++round) {
    std::vector<std::size_t> order(targets);
    for (std::size_t i = 0; i < targets; ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    for (std::size_t t : order) plans.push_back(planner.plan(system, t));
  }
  sim::MotionScript script =
      studyScript(o, seed, slotLen * kSlotsPerTrial * static_cast<double>(plans.size()));
  for (std::size_t j = 0; j < plans.size(); ++j) {
    const std::array<Tremor, 2> tremor{Tremor(op, rng), Tremor(op, rng)};
    for (std::size_t s = 0; s < plans[j].slots.size(); ++s)
      for (std::size_t tool = 0; tool < 2; ++tool) {
        const Slot& slot = plans[j].slots[s];
        const auto keys = reachKeyframes(
            slot.reach[tool], slot.onsetS, plans[j].entry[tool], plans[j].jawDeg[tool], tremor[tool],
            slotLen * static_cast<double>(j * kSlotsPerTrial + s), slotLen, step);
        auto& track = script.tools[tool].keyframes;
        track.insert(track.end(), keys.begin(), keys.end());
      }
  }
  auto simulator = sim::Simulator::create(ctx, std::move(script), studyTools(), cam);
  if (!simulator) return makeError("report menus: " + simulator.message());
  sim::Simulator& sim = **simulator;

  std::vector<TimingTrial> out;
  int frameNumber = 0;
  for (std::size_t j = 0; j < plans.size(); ++j) {
    const TrialPlan& plan = plans[j];
    TimingTrial trial;
    trial.system = system;
    trial.subject = subject;
    trial.trial = static_cast<int>(j);
    trial.target = plan.target;
    trial.reactionS = plan.reactionS;
    OneScanEach scans;
    std::unique_ptr<interaction::Menu> menu = interaction::makeMenu(config, fov, scans);
    vision::ToolTracker tracker(sim.camera(), studyTools());
    OperatorState opState;
    // Gesture: the cross is held until the view changes.
    if (system != MenuMode::Gesture) opState.checkAtS = plan.slots[0].endS() + plan.feedbackS[0];
    interaction::EventList log;
    for (int k = 0;; ++k) {
      const double t = k * step;
      if (t > timeout + kTimeEpsilonS) {
        trial.activationS = timeout;
        break;
      }
      if (t >= opState.pendingAtS - kTimeEpsilonS) {
        opState.slot = opState.pendingSlot;
        opState.slotStartS = t;
        opState.pendingSlot = -1;
        opState.pendingAtS = kNever;
        const double end = t + plan.slots[static_cast<std::size_t>(opState.slot)].endS();
        const bool correction = system == MenuMode::Gesture ? opState.slot == 2 : opState.slot == 1;
        if (correction) ++trial.corrections;
        opState.checkAtS = correction ? kNever : end + plan.feedbackS[1];
      }
      const double scriptT =
          slotLen * static_cast<double>(j * kSlotsPerTrial + static_cast<std::size_t>(opState.slot)) +
          (t - opState.slotStartS);
      auto radiance = sim.renderRadiance(scriptT);
      if (!radiance) return makeError("report menus: " + radiance.message());
      const cv::Mat image = sim.expose(*radiance, frameNumber++);
      const auto& states = tracker.process(image, k, t * 1000.0);
      interaction::SwitchState buttons;
      buttons.button1 = t >= opState.pressAtS - kTimeEpsilonS && t < opState.pressAtS + op.pressHoldS;
      const interaction::EventList events =
          menu->update(tracked::trackedFrameInput(states, studyTools(), sim.camera(), t, k, buttons));
      ++trial.frames;
      bool done = false;
      for (const interaction::Event& e : events) {
        log.push_back(e);
        if (e.type == "gesture" && opState.slot == 0 && opState.pendingSlot < 0) {
          opState.pendingSlot = 1;
          opState.pendingAtS = t + plan.feedbackS[0];
        }
        if ((e.type == "menu_activated" || e.type == "region_selected") && trial.activated.empty()) {
          trial.activated = e.fields.value("item", std::string());
          trial.activationS = e.t;
          done = true;
        }
      }
      if (done) break;
      const bool seen = targetHighlighted(*menu, plan.targetIndex);
      if (t >= opState.checkAtS - kTimeEpsilonS) {
        opState.checkAtS = kNever;
        const int next = opState.slot + 1;
        if (!seen && next < static_cast<int>(plan.slots.size())) {
          opState.pendingSlot = next;
          opState.pendingAtS = t;
        }
      }
      const bool pressOver = opState.presses == 0 || t >= opState.pressAtS + op.pressHoldS;
      if (system == MenuMode::Switch && seen && pressOver) {
        opState.pressAtS = t + plan.buttonS[static_cast<std::size_t>(opState.presses) % kButtonLatencies];
        ++opState.presses;
      }
    }
    trial.presses = opState.presses;
    if (onTrial) onTrial(trial.frames);
    // The session report's reading of the trial's log.
    std::string lines;
    for (const interaction::Event& e : log) lines += e.toJsonLine() + "\n";
    auto session = parseSessionEvents(lines, "report menus");
    if (!session) return makeError(session.message());
    if (system == MenuMode::Gesture && !session->gestures.empty()) {
      trial.fromEnteredS = session->gestures.front().seconds();
      trial.hasFromEntered = true;
    }
    for (const MenuTrial& m : session->menu)
      if (system != MenuMode::Gesture && m.item == trial.activated) {
        trial.fromEnteredS = m.seconds();
        trial.hasFromEntered = true;
      }
    out.push_back(trial);
  }
  return out;
}

}  // namespace ts::report
