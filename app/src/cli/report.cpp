// toolsight report tracking [--out DIR] [--quick] [--jaws] [--seed N] [--subpixel-passes N]
// toolsight report tracking --crossings [--scripts N] [--seed S] [--quick] [--out DIR]
// toolsight report contour [--out DIR] [--quick] [--seed N]
// toolsight report session DIR|events.jsonl
// toolsight report gestures [--quick] [--seed N]
// toolsight report cube [--out DIR] [--quick] [--jaws] [--seed N] [--subpixel-passes N]
// toolsight report menus [--quick] [--seed N] [--subjects N] [--trials N] [--size WxH] [--fps F]
// [--ordinary-s S]
#include <filesystem>
#include <iostream>

#include "app/cli.hpp"
#include "app/cli_flags.hpp"
#include "app/interaction/contour_experiment.hpp"
#include "app/report/crossing_report.hpp"
#include "app/report/cube_ruler.hpp"
#include "app/report/gesture_experiment.hpp"
#include "app/report/menu_timing.hpp"
#include "app/report/session_report.hpp"
#include "app/report/tracking_report.hpp"
#include "core/atomic_file.hpp"
#include "engine/context.hpp"

namespace ts::cli {

namespace {

namespace fs = std::filesystem;

struct ReportArgs {
  std::string name, out;
  bool quick = false, jaws = false, crossings = false;
  std::uint32_t seed = 21;
  bool seedGiven = false;
  int scripts = report::CrossingOptions{}.scripts;
  int subpixelPasses = report::ProtocolOptions{}.subpixelPasses;
  int subjects = 0, trials = 0;  // report menus: 0 = the default (or --quick's)
  std::string size;
  double fps = 0, ordinaryS = -1;
};

// Thesis tables 4.2-4.4: simulated operators through the simulator, the tracker and the menus.
int runMenusReport(const gfx::Context& ctx, const ReportArgs& a) {
  report::MenuTimingOptions o = a.quick ? report::MenuTimingOptions::quick() : report::MenuTimingOptions{};
  if (a.seedGiven) o.seed = a.seed;
  if (a.subjects > 0) o.subjects = a.subjects;
  if (a.trials > 0) o.trials = a.trials;
  if (!a.size.empty())
    if (auto st = parseFrameSize(a.size, o.width, o.height); !st) return fail(st.message());
  if (a.fps > 0) o.fps = a.fps;
  if (a.ordinaryS >= 0) o.ordinaryS = a.ordinaryS;
  auto r = report::runMenuTiming(ctx, o);
  if (!r) return fail(r.message());
  std::cout << report::formatMenuTimingReport(*r);
  return 0;
}

// Tables 3.1.a-c, 3.2, 3.3 on generated organ shapes (no renderer needed).
int runContourReport(const ReportArgs& a) {
  interaction::ContourExperimentOptions o;
  o.seed = a.seed;
  if (a.quick) o.trialsPerDepth = 2, o.userStudyTrials = 12;
  const std::string text = interaction::formatContourReport(interaction::runContourExperiment(o), o);
  std::cout << text;
  if (a.out.empty()) return 0;
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec) return fail(a.out + ": " + ec.message());
  if (auto st = writeFileAtomically(fs::path(a.out) / "contour_report.txt", text); !st)
    return fail(st.message());
  std::cout << "\nreport: " << (fs::path(a.out) / "contour_report.txt").string() << '\n';
  return 0;
}

// Issue 14 §1's trust targets on seeded crossing scripts (seeds seed .. seed + scripts - 1).
int runCrossingReport(const gfx::Context& ctx, const ReportArgs& a) {
  if (a.scripts < 1 || a.scripts > 1000)
    return fail("report: --scripts: value " + std::to_string(a.scripts) + " is not in 1..1000");
  report::CrossingOptions o;
  o.scripts = a.scripts;
  o.quick = a.quick;
  if (a.seedGiven) o.seed = a.seed;
  auto r = report::runCrossingReport(ctx, o);
  if (!r) return fail(r.message());
  std::cout << report::formatCrossingReport(*r);
  if (a.out.empty()) return 0;
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec) return fail(a.out + ": " + ec.message());
  if (auto st = report::writeCrossingCsv(*r, a.out); !st) return fail(st.message());
  std::cout << "\nreport: " << (fs::path(a.out) / "crossing_frames.csv").string() << '\n';
  return 0;
}

// Table 3.4: the 30 mm cube carried onto a ruler at 50-100 mm.
int runCubeReport(const gfx::Context& ctx, const ReportArgs& a) {
  report::CubeRulerOptions o = a.quick ? report::CubeRulerOptions::quick() : report::CubeRulerOptions{};
  o.jaws = a.jaws;
  o.seed = a.seed;
  o.subpixelPasses = a.subpixelPasses;
  auto r = report::runCubeRulerReport(ctx, o);
  if (!r) return fail(r.message());
  std::cout << report::formatCubeRulerReport(*r);
  if (a.out.empty()) return 0;
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec) return fail(a.out + ": " + ec.message());
  if (auto st = report::writeCubeRulerCsv(*r, a.out); !st) return fail(st.message());
  std::cout << "\nreport: " << (fs::path(a.out) / "cube_ruler.csv").string() << '\n';
  return 0;
}

int runReport(const ReportArgs& a, const std::vector<std::string>& extras) {
  if (a.name == "session") {  // per-trial figures of a recorded session's event log
    if (extras.size() != 1) return fail("report session: expected one DIR or events.jsonl");
    auto trials = report::readSessionEvents(extras.front());
    if (!trials) return fail(trials.message());
    std::cout << report::formatSessionReport(*trials);
    return 0;
  }
  if (!extras.empty()) return fail("report: unexpected argument '" + extras.front() + "'");
  if (a.name.empty())
    return fail("report: name the report to run (known: tracking, contour, gestures, cube, menus, session)");
  if (a.name != "tracking" && a.name != "contour" && a.name != "gestures" && a.name != "cube" &&
      a.name != "menus")
    return fail("report: unknown report '" + a.name +
                "' (known: tracking, contour, gestures, cube, menus, session)");
  if (!sim::isSubpixelPassCount(a.subpixelPasses))
    return fail("report: --subpixel-passes: value " + std::to_string(a.subpixelPasses) +
                " is not 1, 2, 4 or 8");
  if (!a.out.empty()) {
    std::error_code ec;
    if (fs::exists(a.out, ec) && !fs::is_directory(a.out, ec))
      return fail(a.out + ": exists and is not a directory");
  }
  if (a.crossings && a.name != "tracking") return fail("report: --crossings: only with the tracking report");
  if (a.name == "contour") return runContourReport(a);
  auto ctx = gfx::Context::create({});
  if (!ctx) return fail(ctx.message());
  if (a.name == "gestures") {  // --seed: the held-out set's
    report::GestureExperimentOptions o =
        a.quick ? report::GestureExperimentOptions::quick() : report::GestureExperimentOptions{};
    if (a.seedGiven) o.testSeed = a.seed;
    auto r = report::runGestureExperiment(**ctx, o);
    if (!r) return fail(r.message());
    std::cout << report::formatGestureReport(*r);
    return 0;
  }
  if (a.name == "cube") return runCubeReport(**ctx, a);
  if (a.name == "menus") return runMenusReport(**ctx, a);
  if (a.crossings) return runCrossingReport(**ctx, a);
  report::ProtocolOptions o;
  o.quick = a.quick;
  o.jaws = a.jaws;
  o.seed = a.seed;
  o.subpixelPasses = a.subpixelPasses;
  auto r = report::runTrackingReport(**ctx, o);
  if (!r) return fail(r.message());
  std::cout << report::formatTrackingReport(*r);
  if (!a.out.empty()) {
    std::error_code ec;
    fs::create_directories(a.out, ec);
    if (ec) return fail(a.out + ": " + ec.message());
    if (auto st = report::writeTrackingCsv(*r, a.out); !st) return fail(st.message());
    std::cout << "\nreport: " << (fs::path(a.out) / "tracking_summary.csv").string()
              << ", tracking_poses.csv, pixel_scale.csv\n";
  }
  return 0;
}

}  // namespace

void registerReport(CLI::App& app, Outcome& outcome) {
  auto args = std::make_shared<ReportArgs>();
  auto* sub = app.add_subcommand("report",
                                 "Reproduce the thesis's experiments in the simulator and print the tables");
  sub->add_option("NAME", args->name,
                  "which report: tracking (thesis table 2.1, figs 2.12/2.13), contour (tables 3.1-3.3), "
                  "gestures (table 4.1), cube (table 3.4), menus (tables 4.2-4.4), session DIR|events.jsonl "
                  "(a recorded session's trials, tables 3.2-4.4)");
  sub->add_option("--out", args->out, "also write CSV files into this directory");
  sub->add_flag("--quick", args->quick, "fewer depths and poses (about a third of the work)");
  sub->add_flag("--jaws", args->jaws, "render the tool's jaw blades");
  sub->add_option("--seed", args->seed,
                  "noise and random-pose seed (default 21; gestures: the held-out set's; "
                  "--crossings: the first script's, default 1)")
      ->check(wholeNumber(0, 4294967295LL))
      ->each([args](const std::string&) { args->seedGiven = true; });
  sub->add_flag("--crossings", args->crossings,
                "tracking: seeded two-tool crossing scripts scored against issue 14's trust targets");
  sub->add_option("--scripts", args->scripts, "with --crossings: how many scripts (default 20)");
  sub->add_option(
      "--subpixel-passes", args->subpixelPasses,
      "renders per frame at rotated-grid offsets: 1, 2, 4 or 8 (default 4; 1 = the simulator's default)");
  sub->add_option("--subjects", args->subjects, "menus: simulated subjects (default 6)")
      ->check(wholeNumber(1, 100));
  sub->add_option("--trials", args->trials, "menus: trials per subject, each over the 4 targets (default 6)")
      ->check(wholeNumber(1, 100));
  sub->add_option("--size", args->size, "menus: frame size WxH (default 320x240)");
  sub->add_option("--fps", args->fps, "menus: frame rate (default 30)")->check(positiveNumber(240));
  sub->add_option(
         "--ordinary-s", args->ordinaryS,
         "menus: seconds of ordinary two-handed motion for the accidental activations (default 60; 0: none)")
      ->check(finiteNumber(0, false, 3600));
  sub->allow_extras();
  sub->footer("Example: toolsight report tracking --quick --out report");
  sub->callback([&outcome, args, sub] { outcome.status = runReport(*args, sub->remaining()); });
}

}  // namespace ts::cli
