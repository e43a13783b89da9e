// `toolsight report menus`: the study loop, the ordinary-motion run and the table.
#include "app/report/menu_timing.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>

#include "app/interaction/menu.hpp"
#include "app/report/gesture_experiment.hpp"
#include "app/sim/simulator.hpp"
#include "app/tracked/tracked_input.hpp"
#include "app/vision/tool_tracker.hpp"
#include "core/progress.hpp"
#include "menu_study.hpp"
#include "printf_format.hpp"

namespace ts::report {

using interaction::MenuMode;

camera::CameraModel studyCamera(const MenuTimingOptions& o) {
  camera::CameraModel cam = camera::defaultCamera(o.width, o.height);
  cam.fov =
      camera::FovCircle{cam.cx, cam.cy, sim::SceneOptions{}.fovRadiusFrac * std::min(o.width, o.height)};
  return cam;
}

interaction::FovCircle studyFov(const camera::CameraModel& cam) {
  const camera::FovCircle f = cam.fovOrFrame();
  return {Eigen::Vector2d(f.cx, f.cy), f.radius};
}

const std::vector<vision::ToolSpec>& studyTools() {
  static const std::vector<vision::ToolSpec> tools = gestureTools();
  return tools;
}

sim::MotionScript studyScript(const MenuTimingOptions& o, std::uint32_t seed, double durationS) {
  sim::MotionScript s;
  s.source = "report menus";
  s.width = o.width;
  s.height = o.height;
  s.fps = o.fps;
  s.durationS = durationS;
  s.scene.noiseSigma = o.noiseSigma;
  s.scene.supersample = o.supersample;
  s.scene.seed = seed;
  for (const vision::ToolSpec& t : studyTools()) s.tools.push_back(sim::ToolTrack{t.name, {}});
  return s;
}

MenuTimingOptions MenuTimingOptions::quick() {
  MenuTimingOptions o;
  o.subjects = 1;
  o.trials = 1;
  o.systems = {MenuMode::Dwell, MenuMode::Switch};
  o.ordinaryS = 10;
  return o;
}

double thesisMeanS(MenuMode system) {
  switch (system) {
    case MenuMode::Gesture:
      return kThesisGestureS;
    case MenuMode::Dwell:
      return kThesisDwellS;
    case MenuMode::Switch:
      return kThesisSwitchS;
  }
  return 0;
}

Result<AccidentalTally> runOrdinaryMotion(const gfx::Context& ctx, const MenuTimingOptions& o) {
  AccidentalTally tally;
  if (o.ordinaryS <= 0) return tally;
  const camera::CameraModel cam = studyCamera(o);
  const interaction::FovCircle fov = studyFov(cam);
  const OrdinaryMotion motion = OrdinaryMotion::draw(o.ordinarySeed, o.ordinary);
  sim::MotionScript script = studyScript(o, o.ordinarySeed, o.ordinaryS);
  const int frames = script.frameCount();
  for (int i = 0; i < frames; ++i) {
    script.tools[0].keyframes.push_back(motion.grasperAt(script.frameTime(i)));
    script.tools[1].keyframes.push_back(motion.scissorsAt(script.frameTime(i)));
  }
  auto simulator = sim::Simulator::create(ctx, std::move(script), studyTools(), cam);
  if (!simulator) return makeError("report menus: " + simulator.message());
  sim::Simulator& sim = **simulator;
  vision::ToolTracker tracker(sim.camera(), studyTools());
  OneScanEach scans;
  std::map<MenuMode, std::unique_ptr<interaction::Menu>> menus;
  interaction::MenuConfig config = interaction::MenuConfig::defaults();
  for (MenuMode m : {MenuMode::Dwell, MenuMode::Switch, MenuMode::Gesture}) {
    config.mode = m;
    menus[m] = interaction::makeMenu(config, fov, scans);
  }
  const double bandInner = config.ring.bandInnerFrac * fov.radius,
               bandOuter = config.ring.bandOuterFrac * fov.radius;
  Progress progress("report menus: ordinary motion", frames);
  for (int i = 0; i < frames; ++i) {
    auto f = sim.frame(i);
    if (!f) return makeError("report menus: " + f.message());
    const double t = sim.script().frameTime(i);
    const auto& states = tracker.process(f->image, i, t * 1000.0);
    const interaction::FrameInput in =
        tracked::trackedFrameInput(states, studyTools(), sim.camera(), t, i, {});
    if (const interaction::ToolSample* g = in.toolWithRole("grasper"); g && g->trusted) {
      ++tally.grasperTrusted;
      const double r = interaction::toPolar(fov, g->tipPx).r;
      if (r >= bandInner && r <= bandOuter) ++tally.inRingBand;
    }
    for (auto& [mode, menu] : menus)
      for (const interaction::Event& e : menu->update(in)) {
        if (e.type == "menu_activated")
          ++(mode == MenuMode::Dwell ? tally.dwellActivations : tally.switchActivations);
        if (e.type == "gesture") ++tally.crossGestures;
        if (e.type == "region_selected") ++tally.regionSelections;
      }
    progress.update(i + 1);
  }
  tally.frames = frames;
  tally.seconds = o.ordinaryS;
  return tally;
}

Result<MenuTimingReport> runMenuTiming(const gfx::Context& ctx, const MenuTimingOptions& o) {
  if (o.subjects < 1 || o.trials < 1)
    return makeError("report menus: subjects and trials must be at least 1");
  if (o.fps <= 0) return makeError("report menus: the frame rate must be positive");
  MenuTimingReport report;
  report.options = o;
  std::int64_t frames = 0;
  for (MenuMode system : o.systems) {
    Progress progress("report menus: " + std::string(interaction::menuModeName(system)), 0);
    for (int subject = 0; subject < o.subjects; ++subject) {
      auto trials = runSubjectTrials(ctx, o, system, subject, [&](int n) { progress.update(frames += n); });
      if (!trials) return makeError(trials.message());
      report.trials.insert(report.trials.end(), trials->begin(), trials->end());
    }
  }
  auto ordinary = runOrdinaryMotion(ctx, o);
  if (!ordinary) return makeError(ordinary.message());
  report.ordinary = *ordinary;
  return report;
}

namespace {

struct Summary {
  int n = 0, correct = 0, wrong = 0, timeouts = 0, corrections = 0, presses = 0, frames = 0;
  double mean = 0, sd = 0, median = 0, fromEnteredMean = 0, reactionMean = 0;
};

Summary summarise(const std::vector<TimingTrial>& trials, MenuMode system, int subject = -1) {
  Summary s;
  std::vector<double> times, entered;
  for (const TimingTrial& t : trials) {
    if (t.system != system || (subject >= 0 && t.subject != subject)) continue;
    ++s.n;
    s.corrections += t.corrections;
    s.presses += t.presses;
    s.frames += t.frames;
    s.reactionMean += t.reactionS;
    if (t.activated.empty()) {
      ++s.timeouts;
      continue;
    }
    if (!t.correct()) {
      ++s.wrong;
      continue;
    }
    ++s.correct;
    times.push_back(t.activationS);
    if (t.hasFromEntered) entered.push_back(t.fromEnteredS);
  }
  if (s.n) s.reactionMean /= s.n;
  if (!times.empty()) {
    for (double v : times) s.mean += v / static_cast<double>(times.size());
    for (double v : times) s.sd += (v - s.mean) * (v - s.mean);
    s.sd = times.size() > 1 ? std::sqrt(s.sd / static_cast<double>(times.size() - 1)) : 0;
    std::sort(times.begin(), times.end());
    const std::size_t n = times.size();
    s.median = n % 2 ? times[n / 2] : 0.5 * (times[n / 2 - 1] + times[n / 2]);
  }
  for (double v : entered) s.fromEnteredMean += v / static_cast<double>(entered.size());
  return s;
}

const char* systemTitle(MenuMode m) {
  switch (m) {
    case MenuMode::Gesture:
      return "gesture (cross)";
    case MenuMode::Dwell:
      return "ring, dwell 1 s";
    case MenuMode::Switch:
      return "ring, switch";
  }
  return "";
}

}  // namespace

std::string formatMenuTimingReport(const MenuTimingReport& r) {
  const MenuTimingOptions& o = r.options;
  std::ostringstream os;
  os << "Menu activation times (thesis §4.4, tables 4.2-4.4): simulated operators, frames rendered,\n"
     << "tracked by the ToolTracker and fed to the menus in lock-step\n";
  os << fmt("%dx%d at %.0f fps, noise sigma %.1f; %d subjects x %d trials x 4 targets per system (seed %u)\n",
            o.width, o.height, o.fps, o.noiseSigma, o.subjects, o.trials, o.seed);
  const OperatorParams& op = o.operatorModel;
  os << fmt(
      "operator: reaction median %.2f s, Fitts MT = %.2f + %.2f log2(D/W + 1) s, tremor %.2f mm RMS "
      "(%.0f-%.0f Hz)\n\n",
      op.reactionMedianS, op.fittsAS, op.fittsBSPerBit, op.tremorRmsMm, op.tremorLowHz, op.tremorHighHz);
  os << "system            trials  ok  wrong  timeout  mean (s)  sd (s)  median (s)  thesis (s)  from "
        "entering (s)\n";
  for (MenuMode m : o.systems) {
    const Summary s = summarise(r.trials, m);
    os << fmt("%-17s %6d %3d %6d %8d %9.2f %7.2f %11.2f %11.2f %18.2f\n", systemTitle(m), s.n, s.correct,
              s.wrong, s.timeouts, s.mean, s.sd, s.median, thesisMeanS(m), s.fromEnteredMean);
  }
  os << "(from entering: ring, the tip entering the sector to the activation; gesture, the cross recognised\n"
     << " to the region selected; as `toolsight report session` reads an event log)\n";
  os << "\nPer subject, mean time from \"Go\" (s)\n" << fmt("%-8s", "subject");
  for (MenuMode m : o.systems) os << fmt(" %16s", systemTitle(m));
  os << '\n';
  for (int subject = 0; subject < o.subjects; ++subject) {
    os << fmt("S%-7d", subject + 1);
    for (MenuMode m : o.systems) os << fmt(" %16.2f", summarise(r.trials, m, subject).mean);
    os << '\n';
  }
  os << "\nOperator: corrective sub-movements, switch presses, frames\n";
  for (MenuMode m : o.systems) {
    const Summary s = summarise(r.trials, m);
    os << fmt("%-17s corrections %3d  presses %4d  frames %6d  mean reaction %.2f s\n", systemTitle(m),
              s.corrections, s.presses, s.frames, s.reactionMean);
  }
  const AccidentalTally& a = r.ordinary;
  if (a.frames > 0) {
    os << fmt(
        "\nAccidental activations over %.1f min of ordinary two-handed motion (%d frames, amplitude x%.1f)\n",
        a.seconds / 60.0, a.frames, o.ordinary.amplitudeScale);
    os << fmt("  grasper trusted on %d frames, its tip in the ring's band on %d\n", a.grasperTrusted,
              a.inRingBand);
    os << fmt("  ring, dwell 1 s:  %d activations\n", a.dwellActivations);
    os << fmt("  ring, switch:     %d activations (no press is part of ordinary motion)\n",
              a.switchActivations);
    os << fmt("  gesture (cross):  %d cross gestures, %d regions selected\n", a.crossGestures,
              a.regionSelections);
  }
  return os.str();
}

}  // namespace ts::report
