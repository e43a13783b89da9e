// The quick protocol of `report contour` against the targets
// (issue 12 §2): spline alone, 12 seeds: mean IoU ≥ 0.95, area error ≤ 1 %;
// spline + snake on the frame, 8 seeds: mean IoU ≥ 0.97, area error ≤ 1.5 %.
#include <gtest/gtest.h>

#include "app/interaction/contour_experiment.hpp"

namespace ts::interaction {

namespace {

struct Means {
  double iou = 0, areaErrorPct = 0;
};

Means meanOf(const std::vector<ContourTableRow>& rows, int seeds, bool snake) {
  Means m;
  int n = 0;
  for (const ContourTableRow& r : rows)
    if (r.seeds == seeds && r.depthMm != 0) {
      const MethodStats& s = snake ? r.snake : r.spline;
      m.iou += s.iou, m.areaErrorPct += s.meanAbsErrorPct, ++n;
    }
  if (n > 0) m.iou /= n, m.areaErrorPct /= n;
  return m;
}

}  // namespace

TEST(ContourExperiment, QuickProtocolMeetsTheTargets) {
  ContourExperimentOptions o;
  o.trialsPerDepth = 2;
  o.seedCounts = {12, 8};
  o.depthsMm = {50, 70, 100};
  o.userStudyTrials = 0;
  const std::vector<ContourTableRow> rows = runContourExperiment(o);
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_NEAR(rows[0].actualPx, 40935, 0.01 * 40935);  // the thesis's count at 50 mm
  const Means spline12 = meanOf(rows, 12, false), snake8 = meanOf(rows, 8, true);
  EXPECT_GE(spline12.iou, 0.95);
  EXPECT_LE(spline12.areaErrorPct, 1.0);
  EXPECT_GE(snake8.iou, 0.97);
  EXPECT_LE(snake8.areaErrorPct, 1.5);
  // The straight join loses area at every depth, as the thesis's tables show.
  for (const ContourTableRow& r : rows)
    EXPECT_LT(r.polygon.meanAreaPx, r.actualPx) << r.seeds << " " << r.depthMm;
  const std::string text = formatContourReport(rows, o);
  EXPECT_NE(text.find("Table 3.1.a"), std::string::npos);
  EXPECT_NE(text.find("39614"), std::string::npos);  // the thesis's 12-seed mean at 50 mm, beside ours
}

}  // namespace ts::interaction
