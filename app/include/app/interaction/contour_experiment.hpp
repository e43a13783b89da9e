#pragma once
// `toolsight report contour`: the thesis's segmentation accuracy study
// (§3.3.2, tables 3.1.a–c; user studies §3.3.3 and §3.4, tables 3.2 and 3.3)
// rerun on generated organ shapes (organ_phantom.hpp). At each depth the true
// region has the thesis's actual pixel count; 12, 10 and 8 seeds are spaced
// evenly on its boundary and each moved by the tracker's placement error.
// Each trial is measured for the spline (the thesis's method), the straight
// join (fig. 3.3.b) and the spline refined by the active contour on a
// synthetic frame, by area (the thesis's criterion) and by shape (§5.3.2).
#include <cstdint>
#include <string>
#include <vector>

#include "app/interaction/active_contour.hpp"
#include "app/interaction/organ_phantom.hpp"

namespace ts::interaction {

struct ContourExperimentOptions {
  std::uint32_t seed = 21;
  int trialsPerDepth = 5;  // the thesis's 5 trials (table 3.1)
  std::vector<int> seedCounts{12, 10, 8};
  std::vector<int> depthsMm{50, 60, 70, 80, 90, 100};
  double placementErrorPx = 1.5;  // per-axis σ of a seed around the boundary
  double splineSpacingPx = 1.0;   // dense sampling of the spline
  bool snake = true;              // refine on a synthetic frame too
  int userStudyTrials = 36;       // tables 3.2/3.3: 6 subjects × 6 trials, 12 seeds, 70 mm
  OrganPhantomParams phantom;
  ActiveContourParams activeContour;
};

// The mean over one group's trials.
struct MethodStats {
  double meanAreaPx = 0, stdAreaPx = 0;
  double errorOfMeanPct = 0;   // |mean area − actual| / actual, as the thesis computes it
  double meanAbsErrorPct = 0;  // mean over trials of |area − actual| / actual
  double iou = 0, dice = 0, meanDistancePx = 0, hausdorffPx = 0;
};

struct ThesisRow {
  double meanPx = 0, actualPx = 0, errorPct = 0, stdPx = 0;
};

struct ContourTableRow {
  int seeds = 0;
  int depthMm = 0;  // 0: the user-study row (12 seeds at 70 mm)
  int trials = 0;
  double actualPx = 0;  // mean true pixel count of the generated regions
  MethodStats spline, polygon, snake;
  ThesisRow thesis;
  double snakeMedianMs = 0;  // wall time of one refinement, median over the group
};

// Rows for every seed count × depth, then one user-study row.
std::vector<ContourTableRow> runContourExperiment(const ContourExperimentOptions& options);
// The tables, thesis values beside the measured ones, then the means per seed count.
std::string formatContourReport(const std::vector<ContourTableRow>& rows,
                                const ContourExperimentOptions& options);

}  // namespace ts::interaction
