// Crossing scripts through the simulator and the ToolTracker, scored per tool-frame.
#include "app/report/crossing_report.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "app/sim/simulator.hpp"
#include "app/vision/tool_tracker.hpp"
#include "core/atomic_file.hpp"
#include "core/progress.hpp"
#include "printf_format.hpp"

namespace ts::report {

namespace {

const sim::ToolTruth* truthOf(const std::vector<sim::ToolTruth>& truth, const std::string& tool) {
  for (const sim::ToolTruth& t : truth)
    if (t.tool == tool) return &t;
  return nullptr;
}

std::string tallyColumns(const CrossingTally& t) {
  return fmt("%6d %7d %6d %7d %6.1f%% %5d %5d %6.2f %6.2f %6.2f", t.toolFrames, t.trusted, t.mostlyVisible,
             t.mostlyVisibleTrusted, 100.0 * t.trustedShare(), t.gross, t.swaps, t.worstAbs.x(),
             t.worstAbs.y(), t.worstAbs.z());
}

}  // namespace

void CrossingTally::add(const CrossingToolFrame& f) {
  ++toolFrames;
  trusted += f.trusted ? 1 : 0;
  mostlyVisible += f.mostlyVisible ? 1 : 0;
  mostlyVisibleTrusted += f.mostlyVisible && f.trusted ? 1 : 0;
  gross += f.gross ? 1 : 0;
  swaps += f.swapped ? 1 : 0;
  if (f.trusted) worstAbs = worstAbs.cwiseMax(f.error.cwiseAbs());
}

void CrossingTally::add(const CrossingTally& t) {
  toolFrames += t.toolFrames;
  trusted += t.trusted;
  mostlyVisible += t.mostlyVisible;
  mostlyVisibleTrusted += t.mostlyVisibleTrusted;
  gross += t.gross;
  swaps += t.swaps;
  worstAbs = worstAbs.cwiseMax(t.worstAbs);
}

CrossingToolFrame scoreToolFrame(bool trusted, const Eigen::Vector3d& stateMm, double visibleFraction,
                                 bool truthVisible, const Eigen::Vector3d& ownTruthMm,
                                 const Eigen::Vector3d& otherTruthMm) {
  CrossingToolFrame f;
  f.trusted = trusted;
  f.visibleFraction = visibleFraction;
  f.mostlyVisible = truthVisible && visibleFraction >= kMostlyVisible;
  f.error = stateMm - ownTruthMm;
  if (trusted) {
    f.gross = std::abs(f.error.z()) > kGrossZMm || std::abs(f.error.x()) > kGrossXYMm ||
              std::abs(f.error.y()) > kGrossXYMm;
    f.swapped = (stateMm - otherTruthMm).norm() < f.error.norm();
  }
  return f;
}

std::vector<CrossingScript> crossingScripts(const CrossingOptions& options) {
  CrossingRanges ranges = options.ranges;
  if (options.quick) ranges.durationS = 1.0;
  const camera::CameraModel camera = camera::defaultCamera(640, 480);
  std::vector<CrossingScript> out;
  for (int k = 0; k < options.scripts; ++k)
    out.push_back(crossingScript(options.seed + static_cast<std::uint32_t>(k), camera, ranges));
  return out;
}

Result<CrossingScriptResult> runCrossingScript(const gfx::Context& ctx, const CrossingScript& script) {
  const sim::MotionScript& ms = script.script;
  auto sim = sim::Simulator::create(ctx, ms, script.tools, camera::defaultCamera(ms.width, ms.height));
  if (!sim) return makeError("report tracking --crossings: " + sim.message());
  vision::ToolTracker tracker((*sim)->camera(), script.tools);
  CrossingScriptResult result;
  result.script = script;
  for (int i = 0; i < (*sim)->frameCount(); ++i) {
    auto f = (*sim)->frame(i);
    if (!f) return makeError("report tracking --crossings: " + f.message());
    const std::vector<vision::ToolState>& states = tracker.process(f->image, f->index, f->timeMs);
    for (const vision::ToolState& st : states) {
      const sim::ToolTruth* own = truthOf(f->truth, st.tool);
      const sim::ToolTruth* other = nullptr;
      for (const sim::ToolTruth& t : f->truth)
        if (t.tool != st.tool) other = &t;
      if (own == nullptr || other == nullptr) return makeError("report tracking --crossings: truth missing");
      CrossingToolFrame tf = scoreToolFrame(st.trusted(), st.positionMm, own->visibleFraction, own->visible,
                                            own->positionMm, other->positionMm);
      tf.frame = i;
      tf.tool = st.toolIndex;
      tf.confidence = st.confidence;
      tf.flags = st.flags;
      result.tally.add(tf);
      result.frames.push_back(tf);
    }
  }
  return result;
}

Result<CrossingReport> runCrossingReport(const gfx::Context& ctx, const CrossingOptions& options) {
  CrossingReport report;
  report.options = options;
  const std::vector<CrossingScript> scripts = crossingScripts(options);
  Progress progress("report tracking --crossings: scripts", static_cast<std::int64_t>(scripts.size()));
  for (const CrossingScript& script : scripts) {
    progress.update(static_cast<std::int64_t>(report.scripts.size()));
    auto r = runCrossingScript(ctx, script);
    if (!r) return r.error();
    report.total.add(r->tally);
    report.scripts.push_back(std::move(r).value());
  }
  return report;
}

std::string formatCrossingReport(const CrossingReport& report) {
  const CrossingOptions& o = report.options;
  const CrossingRanges& r = o.ranges;
  std::string s;
  s += "Trust on two-tool crossing scripts (issue 14 §1), simulated endoscope 640x480, fx = fy = 500 px\n";
  s += fmt(
      "%d scripts, seeds %u..%u, %.0f s at %.0f fps each; back marker %.0f-%.0f mm, front tip %.0f-%.0f mm "
      "nearer, crossing %.0f-%.0f deg, jaws %.0f-%.0f deg, breathing %.0f-%.0f mm\n",
      o.scripts, o.seed, o.seed + static_cast<std::uint32_t>(std::max(0, o.scripts - 1)),
      o.quick ? 1.0 : r.durationS, r.fps, r.backDepthMm.lo, r.backDepthMm.hi, r.depthGapMm.lo,
      r.depthGapMm.hi, r.crossingAngleDeg.lo, r.crossingAngleDeg.hi, r.jawDeg.lo, r.jawDeg.hi,
      r.breathingMm.lo, r.breathingMm.hi);
  s += fmt(
      "gross: trusted and > %.0f mm off in z or > %.0f mm in x, y; swap: trusted and nearer the other tool; "
      ">=70%%: truth visible_fraction >= %.2f\n",
      kGrossZMm, kGrossXYMm, kMostlyVisible);
  s += "\n seed front   z_f   z_b angle | t-frms trusted >=70% trusted  share gross swaps  max_x  max_y  "
       "max_z\n";
  for (const CrossingScriptResult& sr : report.scripts) {
    const CrossingScript& c = sr.script;
    s += fmt("%5u %-6.6s %5.1f %5.1f %5.0f | ", c.seed,
             c.tools[static_cast<std::size_t>(c.frontTool)].name.c_str(), c.frontDepthMm, c.backDepthMm,
             c.crossingAngleDeg);
    s += tallyColumns(sr.tally) + "\n";
  }
  s += "total                         | " + tallyColumns(report.total) + "\n";
  const CrossingTally& t = report.total;
  s +=
      fmt("\ntargets: no gross error: %s (%d); >= %.0f %% of >=70%%-visible trusted: %s (%.1f %%); no swap: "
          "%s (%d)\n",
          t.gross == 0 ? "met" : "missed", t.gross, 100 * kTargetTrustedShare,
          t.trustedShare() >= kTargetTrustedShare ? "met" : "missed", 100 * t.trustedShare(),
          t.swaps == 0 ? "met" : "missed", t.swaps);
  return s;
}

Status writeCrossingCsv(const CrossingReport& report, const std::filesystem::path& dir) {
  std::string csv =
      "seed,frame,tool,trusted,visible_fraction,mostly_visible,confidence,flags,err_x_mm,err_y_mm,"
      "err_z_mm,gross,swapped\n";
  for (const CrossingScriptResult& sr : report.scripts) {
    for (const CrossingToolFrame& f : sr.frames) {
      csv += fmt("%u,%d,%s,%d,%.4f,%d,%.4f,%s,%.4f,%.4f,%.4f,%d,%d\n", sr.script.seed, f.frame,
                 sr.script.tools[static_cast<std::size_t>(f.tool)].name.c_str(), f.trusted ? 1 : 0,
                 f.visibleFraction, f.mostlyVisible ? 1 : 0, f.confidence, vision::flagNames(f.flags).c_str(),
                 f.error.x(), f.error.y(), f.error.z(), f.gross ? 1 : 0, f.swapped ? 1 : 0);
    }
  }
  return writeFileAtomically(dir / "crossing_frames.csv", csv);
}

}  // namespace ts::report
