#include "app/interaction/contour_experiment.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <map>
#include <random>

#include "app/interaction/closed_spline.hpp"

namespace ts::interaction {

namespace {

// Thesis tables 3.1.a–c: mean of 5 trials, actual count, error %, std per depth.
const std::map<int, std::map<int, ThesisRow>>& thesisTables() {
  static const std::map<int, std::map<int, ThesisRow>> t{{12,
                                                          {{50, {39614, 40935, 3.23, 496.77}},
                                                           {60, {30767, 31812, 3.28, 410.12}},
                                                           {70, {22758, 23479, 3.07, 290.80}},
                                                           {80, {17606, 18170, 3.10, 240.97}},
                                                           {90, {13919, 14375, 3.17, 207.96}},
                                                           {100, {11512, 11880, 3.08, 259.65}}}},
                                                         {10,
                                                          {{50, {38396, 40935, 6.20, 575.41}},
                                                           {60, {29805, 31812, 6.31, 503.63}},
                                                           {70, {22007, 23479, 6.27, 304.75}},
                                                           {80, {17058, 18170, 6.12, 454.26}},
                                                           {90, {13475, 14375, 6.26, 446.51}},
                                                           {100, {11139, 11880, 6.24, 310.44}}}},
                                                         {8,
                                                          {{50, {37423, 40935, 8.58, 704.84}},
                                                           {60, {28659, 31812, 9.91, 615.22}},
                                                           {70, {21512, 23479, 8.38, 742.02}},
                                                           {80, {16638, 18170, 8.43, 482.57}},
                                                           {90, {13188, 14375, 8.26, 464.37}},
                                                           {100, {10715, 11880, 9.81, 414.68}}}}};
  return t;
}
constexpr int kUserStudyDepthMm = 70;
constexpr int kUserStudySeeds = 12;
constexpr double kUserStudyMouseErrorPct = 3.99;   // table 3.2, total error %
constexpr double kUserStudySwitchErrorPct = 3.61;  // table 3.3, total error %
constexpr double kUserStudyMouseStd = 796.61, kUserStudySwitchStd = 409.57;

struct Trial {
  RegionComparison spline, polygon, snake;
  double snakeMs = 0;
};

MethodStats summarise(const std::vector<RegionComparison>& c, double actual) {
  MethodStats s;
  if (c.empty()) return s;
  const auto n = static_cast<double>(c.size());
  for (const RegionComparison& r : c) {
    s.meanAreaPx += r.areaPx / n;
    s.meanAbsErrorPct += r.areaErrorPct / n;
    s.iou += r.iou / n;
    s.dice += r.dice / n;
    s.meanDistancePx += r.meanDistancePx / n;
    s.hausdorffPx += r.hausdorffPx / n;
  }
  double var = 0;
  for (const RegionComparison& r : c) var += (r.areaPx - s.meanAreaPx) * (r.areaPx - s.meanAreaPx);
  s.stdAreaPx = c.size() > 1 ? std::sqrt(var / (n - 1)) : 0;
  s.errorOfMeanPct = 100.0 * std::abs(s.meanAreaPx - actual) / actual;
  return s;
}

Trial runTrial(double areaPx, int seeds, const ContourExperimentOptions& o, std::mt19937& rng) {
  const OrganShape shape = randomOrganShape(areaPx, o.phantom, rng);
  const cv::Mat truth = shape.mask(o.phantom.imageSize);
  const Polyline2 seedPx = placeSeeds(shape, seeds, o.placementErrorPx, rng);
  Trial t;
  const auto spline = ClosedSpline2::fit(seedPx);
  if (!spline) return t;  // coincident seeds: cannot happen at these spacings
  const Polyline2 dense = spline->sampleBySpacing(o.splineSpacingPx);
  t.spline = compareRegions(rasterizeContour(dense, o.phantom.imageSize), truth);
  t.polygon = compareRegions(rasterizeContour(seedPx, o.phantom.imageSize), truth);
  if (o.snake) {
    const cv::Mat frame = renderOrganFrame(shape, o.phantom, rng);
    const auto start = std::chrono::steady_clock::now();
    const auto refined = refineContour(frame, dense, seedPx, o.activeContour);
    t.snakeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (refined) t.snake = compareRegions(rasterizeContour(refined->contour, o.phantom.imageSize), truth);
  }
  return t;
}

ContourTableRow runGroup(int seeds, int depthMm, int trials, double areaPx, const ContourExperimentOptions& o,
                         std::mt19937& rng) {
  std::vector<RegionComparison> spline, polygon, snake;
  std::vector<double> ms;
  double actual = 0;
  for (int k = 0; k < trials; ++k) {
    const Trial t = runTrial(areaPx, seeds, o, rng);
    spline.push_back(t.spline);
    polygon.push_back(t.polygon);
    if (o.snake) snake.push_back(t.snake), ms.push_back(t.snakeMs);
    actual += t.spline.truthAreaPx / trials;
  }
  ContourTableRow row;
  row.seeds = seeds;
  row.depthMm = depthMm;
  row.trials = trials;
  row.actualPx = actual;
  row.spline = summarise(spline, actual);
  row.polygon = summarise(polygon, actual);
  row.snake = summarise(snake, actual);
  if (!ms.empty()) {
    std::nth_element(ms.begin(), ms.begin() + static_cast<std::ptrdiff_t>(ms.size() / 2), ms.end());
    row.snakeMedianMs = ms[ms.size() / 2];
  }
  return row;
}

}  // namespace

std::vector<ContourTableRow> runContourExperiment(const ContourExperimentOptions& o) {
  std::mt19937 rng(o.seed);
  std::vector<ContourTableRow> rows;
  const auto& tables = thesisTables();
  for (const int seeds : o.seedCounts)
    for (const int depth : o.depthsMm) {
      ThesisRow thesis{};
      double actual = 0;
      if (const auto t = tables.find(seeds); t != tables.end())
        if (const auto d = t->second.find(depth); d != t->second.end()) thesis = d->second;
      // Depths outside the thesis's: scale its 70 mm count by (70 / depth)².
      actual = thesis.actualPx > 0 ? thesis.actualPx
                                   : tables.at(12).at(kUserStudyDepthMm).actualPx *
                                         std::pow(static_cast<double>(kUserStudyDepthMm) / depth, 2);
      ContourTableRow row = runGroup(seeds, depth, o.trialsPerDepth, actual, o, rng);
      row.thesis = thesis;
      rows.push_back(row);
    }
  if (o.userStudyTrials > 0) {
    const double actual = tables.at(kUserStudySeeds).at(kUserStudyDepthMm).actualPx;
    ContourTableRow row = runGroup(kUserStudySeeds, 0, o.userStudyTrials, actual, o, rng);
    row.thesis = ThesisRow{0, actual, kUserStudyMouseErrorPct, kUserStudyMouseStd};
    rows.push_back(row);
  }
  return rows;
}

namespace {

__attribute__((format(printf, 1, 2))) std::string line(const char* fmt, ...) {
  char buf[1024];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return std::string(buf) + "\n";
}

std::string methodCells(const MethodStats& s) {
  return line("%8.0f %6.2f %6.2f %6.3f %5.2f %5.2f", s.meanAreaPx, s.errorOfMeanPct, s.meanAbsErrorPct, s.iou,
              s.meanDistancePx, s.hausdorffPx);
}

}  // namespace

std::string formatContourReport(const std::vector<ContourTableRow>& rows, const ContourExperimentOptions& o) {
  std::string out = line(
      "Seed-point contour accuracy (thesis §3.3, tables 3.1.a-c, 3.2, 3.3): generated organ shapes, %d "
      "trials per "
      "depth,\nseeds evenly spaced on the true boundary and moved by a Gaussian of %.2f px per axis; seed "
      "%u.",
      o.trialsPerDepth, o.placementErrorPx, o.seed);
  out +=
      "area = pixels whose centre is inside the contour; err = |mean - actual| / actual (the thesis's); "
      "|err| = mean per-trial error;\nIoU, d (mean boundary distance, px) and H (Hausdorff, px) against the "
      "true "
      "mask. snake = spline refined by the active contour on a synthetic frame.\n";
  const char* head =
      "depth  actual | thesis: mean   err%    std | spline: mean   err%  |err|%   IoU     d     H | polygon "
      "IoU | "
      "snake: mean   err%  |err|%   IoU     d     H   ms\n";
  int current = -1;
  const char tableLetter[] = {'a', 'b', 'c'};
  int tableIndex = 0;
  for (const ContourTableRow& r : rows) {
    if (r.depthMm == 0) continue;
    if (r.seeds != current) {
      current = r.seeds;
      out += line("\nTable 3.1.%c — %d seed points", tableIndex < 3 ? tableLetter[tableIndex] : '?', r.seeds);
      ++tableIndex;
      out += head;
    }
    std::string s = methodCells(r.spline), k = methodCells(r.snake);
    s.pop_back(), k.pop_back();
    out += line("%3dmm %7.0f | %12.0f %6.2f %6.1f | %s |   %6.3f    | %s %4.1f", r.depthMm, r.actualPx,
                r.thesis.meanPx, r.thesis.errorPct, r.thesis.stdPx, s.c_str(), r.polygon.iou, k.c_str(),
                r.snakeMedianMs);
  }
  out += "\nMeans over depths (per seed count):\n";
  out +=
      "seeds | thesis err% | spline |err|%  IoU     d     H | polygon |err|%  IoU | snake |err|%  IoU     d  "
      "   H\n";
  for (const int seeds : o.seedCounts) {
    MethodStats sp, po, sn;
    double thesisErr = 0;
    int n = 0;
    for (const ContourTableRow& r : rows)
      if (r.seeds == seeds && r.depthMm != 0) {
        ++n;
        thesisErr += r.thesis.errorPct;
        sp.meanAbsErrorPct += r.spline.meanAbsErrorPct, sp.iou += r.spline.iou;
        sp.meanDistancePx += r.spline.meanDistancePx, sp.hausdorffPx += r.spline.hausdorffPx;
        po.meanAbsErrorPct += r.polygon.meanAbsErrorPct, po.iou += r.polygon.iou;
        sn.meanAbsErrorPct += r.snake.meanAbsErrorPct, sn.iou += r.snake.iou;
        sn.meanDistancePx += r.snake.meanDistancePx, sn.hausdorffPx += r.snake.hausdorffPx;
      }
    if (n == 0) continue;
    out += line("%5d | %11.2f | %13.2f %6.3f %5.2f %5.2f | %14.2f %6.3f | %12.2f %6.3f %5.2f %5.2f", seeds,
                thesisErr / n, sp.meanAbsErrorPct / n, sp.iou / n, sp.meanDistancePx / n, sp.hausdorffPx / n,
                po.meanAbsErrorPct / n, po.iou / n, sn.meanAbsErrorPct / n, sn.iou / n, sn.meanDistancePx / n,
                sn.hausdorffPx / n);
  }
  for (const ContourTableRow& r : rows) {
    if (r.depthMm != 0) continue;
    out += line(
        "\nUser study (tables 3.2, 3.3): %d seeds at %d mm, %d trials; actual %.0f px\n"
        "  thesis: error %.2f %% (mouse), %.2f %% (wireless switch); std %.1f / %.1f px\n"
        "  here:   spline err %.2f %%, |err| %.2f %%, std %.1f px, IoU %.3f; snake |err| %.2f %%, IoU %.3f",
        r.seeds, kUserStudyDepthMm, r.trials, r.actualPx, kUserStudyMouseErrorPct, kUserStudySwitchErrorPct,
        kUserStudyMouseStd, kUserStudySwitchStd, r.spline.errorOfMeanPct, r.spline.meanAbsErrorPct,
        r.spline.stdAreaPx, r.spline.iou, r.snake.meanAbsErrorPct, r.snake.iou);
  }
  return out;
}

}  // namespace ts::interaction
