#pragma once
// `toolsight report tracking --crossings`: seeded crossing scripts
// (crossing_scripts.hpp) rendered by the simulator and tracked in lock-step by
// the real ToolTracker, scored against issue 14 §1's targets: no trusted
// tool-frame off by more than 3 mm in z or 1 mm in x, y; >= 95 % of the
// tool-frames whose marker is >= 70 % visible trusted; no identity swap.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "app/report/crossing_scripts.hpp"
#include "core/result.hpp"
#include "engine/context_fwd.hpp"

namespace ts::report {

constexpr double kGrossZMm = 3.0;       // issue 14 §1: a trusted pose is never further off in z
constexpr double kGrossXYMm = 1.0;      // nor in x or y
constexpr double kMostlyVisible = 0.7;  // "marker >= 70 % visible"
constexpr double kTargetTrustedShare = 0.95;

struct CrossingOptions {
  int scripts = 20;
  std::uint32_t seed = 1;  // script k uses seed + k
  bool quick = false;      // 1 s scripts (the crossing in the middle third)
  CrossingRanges ranges;
};

// One tool in one frame.
struct CrossingToolFrame {
  int frame = 0, tool = 0;
  bool trusted = false, mostlyVisible = false, gross = false, swapped = false;
  double visibleFraction = 0, confidence = 0;
  std::uint32_t flags = 0;
  Eigen::Vector3d error{0, 0, 0};  // state - truth, mm (meaningful when trusted)
};

struct CrossingTally {
  int toolFrames = 0, trusted = 0, mostlyVisible = 0, mostlyVisibleTrusted = 0, gross = 0, swaps = 0;
  Eigen::Vector3d worstAbs{0, 0, 0};  // max |error| per axis over the trusted, mm
  void add(const CrossingToolFrame& f);
  void add(const CrossingTally& t);
  [[nodiscard]] double trustedShare() const {
    return mostlyVisible > 0 ? static_cast<double>(mostlyVisibleTrusted) / mostlyVisible : 1.0;
  }
};

struct CrossingScriptResult {
  CrossingScript script;
  CrossingTally tally;
  std::vector<CrossingToolFrame> frames;
};

struct CrossingReport {
  CrossingOptions options;
  std::vector<CrossingScriptResult> scripts;
  CrossingTally total;
};

// Scores one tracked state against its truth and the other tool's truth (swap: nearer
// to the other tool's position than to its own).
CrossingToolFrame scoreToolFrame(bool trusted, const Eigen::Vector3d& stateMm, double visibleFraction,
                                 bool truthVisible, const Eigen::Vector3d& ownTruthMm,
                                 const Eigen::Vector3d& otherTruthMm);

// The options' scripts (quick: durationS = 1).
std::vector<CrossingScript> crossingScripts(const CrossingOptions& options);

Result<CrossingScriptResult> runCrossingScript(const gfx::Context& ctx, const CrossingScript& script);
Result<CrossingReport> runCrossingReport(const gfx::Context& ctx, const CrossingOptions& options);

// The table for stdout: one row per script, then the total and the targets' verdicts.
std::string formatCrossingReport(const CrossingReport& report);
// DIR/crossing_frames.csv: one row per tool-frame (written whole or not at all).
Status writeCrossingCsv(const CrossingReport& report, const std::filesystem::path& dir);

}  // namespace ts::report
