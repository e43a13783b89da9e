// Issue 3 §5: fused colour test + sparse labelling vs the plain OpenCV
// pipeline, single thread, on analytic-renderer frames (one blue tool).
#include <benchmark/benchmark.h>

#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "analytic_endoscope.hpp"
#include "app/vision/blob_detector.hpp"
#include "app/vision/marker_measurement.hpp"
#include "app/vision/tool_tracker.hpp"

namespace tv = ts::vision;

namespace {

struct Fixture {
  ts::camera::CameraModel cam;
  tv::ToolSpec spec;
  cv::Mat frame;
  cv::Point2d centroid;
};

const Fixture& fixture(int w, int h) {
  static std::map<int, Fixture> cache;  // NOLINT: rendered once per size
  auto it = cache.find(w);
  if (it != cache.end()) return it->second;
  Fixture f;
  f.cam.width = w;
  f.cam.height = h;
  f.cam.fx = f.cam.fy = 500.0 * h / 480.0;
  f.cam.cx = (w - 1) / 2.0;
  f.cam.cy = (h - 1) / 2.0;
  f.cam.fov = ts::camera::FovCircle{f.cam.cx, f.cam.cy, 0.49 * h};
  f.spec.name = "grasper";
  f.spec.hueLoDeg = 200;
  f.spec.hueHiDeg = 250;
  tv::testing::AnalyticScene sc;
  sc.camera = f.cam;
  tv::testing::AnalyticTool t;
  t.tip = {4, 2, 60};
  t.towardsEntry = {-1, -0.6, -0.5};
  sc.tools = {t};
  f.frame = tv::testing::renderAnalytic(sc);
  const Eigen::Vector2d c = f.cam.project(t.tip);
  f.centroid = {c.x(), c.y()};
  return cache.emplace(w, std::move(f)).first->second;
}

void BM_TrackFullFrame(benchmark::State& state, int w, int h) {
  cv::setNumThreads(1);
  const Fixture& f = fixture(w, h);
  tv::ColourClassifier cls({f.spec});
  tv::BlobDetector det(cls, *f.cam.fov, {12, false});
  std::vector<tv::Blob> blobs;
  for (auto _ : state) {
    det.detect(f.frame, cv::Rect(0, 0, f.frame.cols, f.frame.rows), 1, blobs);
    benchmark::DoNotOptimize(blobs.data());
  }
  state.counters["blobs"] = static_cast<double>(blobs.size());
}

void BM_TrackROI(benchmark::State& state, int w, int h) {
  cv::setNumThreads(1);
  const Fixture& f = fixture(w, h);
  tv::ColourClassifier cls({f.spec});
  tv::BlobDetector det(cls, *f.cam.fov, {12, false});
  std::vector<tv::Blob> blobs;
  // The tracker's window (TrackerConfig::roiScale marker breadths around the
  // prediction; a tool at rest adds no motion margin).
  const int half = static_cast<int>(tv::TrackerConfig{}.roiScale * f.cam.fx * 5.0 / 60.0);
  const cv::Rect roi(static_cast<int>(f.centroid.x) - half, static_cast<int>(f.centroid.y) - half, 2 * half,
                     2 * half);
  for (auto _ : state) {
    det.detect(f.frame, roi, 1, blobs);
    benchmark::DoNotOptimize(blobs.data());
  }
  state.counters["blobs"] = static_cast<double>(blobs.size());
}

void BM_OpenCVPipeline(benchmark::State& state, int w, int h) {
  cv::setNumThreads(1);
  const Fixture& f = fixture(w, h);
  const double k = 255.0 / 360.0;
  const cv::Scalar lo(std::ceil(f.spec.hueLoDeg * k), std::ceil(f.spec.minSaturation * 255),
                      std::ceil(f.spec.minValue * 255));
  const cv::Scalar hi(std::floor(f.spec.hueHiDeg * k), 255, 255);
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
  cv::Mat hsv, mask, labels, stats, cents;
  int n = 0;
  for (auto _ : state) {
    cv::cvtColor(f.frame, hsv, cv::COLOR_BGR2HSV_FULL);
    cv::inRange(hsv, lo, hi, mask);
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN, kernel);
    n = cv::connectedComponentsWithStats(mask, labels, stats, cents, 8);
    benchmark::DoNotOptimize(n);
  }
  state.counters["blobs"] = n - 1;
}

// The sub-pixel measurement of the one marker blob (not part of the
// issue's detection targets, reported beside them).
void BM_MeasureMarker(benchmark::State& state, int w, int h) {
  cv::setNumThreads(1);
  const Fixture& f = fixture(w, h);
  tv::ColourClassifier cls({f.spec});
  tv::BlobDetector det(cls, *f.cam.fov, {12, true});
  std::vector<tv::Blob> blobs;
  det.detect(f.frame, cv::Rect(0, 0, f.frame.cols, f.frame.rows), 1, blobs);
  if (blobs.empty()) {
    state.SkipWithError("no blob");
    return;
  }
  for (auto _ : state) {
    tv::MarkerMeasurement m = tv::measureMarker(f.frame, blobs[0], f.spec, f.cam);
    benchmark::DoNotOptimize(m.positionMm);
  }
}

// Names as the issue spells them: BM_<name>/<W>x<H>.
const bool kRegistered = [] {
  for (auto [w, h] : {std::pair{640, 480}, std::pair{1920, 1080}}) {
    const std::string size = "/" + std::to_string(w) + "x" + std::to_string(h);
    benchmark::RegisterBenchmark(("BM_TrackFullFrame" + size).c_str(), BM_TrackFullFrame, w, h);
    benchmark::RegisterBenchmark(("BM_TrackROI" + size).c_str(), BM_TrackROI, w, h);
    benchmark::RegisterBenchmark(("BM_OpenCVPipeline" + size).c_str(), BM_OpenCVPipeline, w, h);
    benchmark::RegisterBenchmark(("BM_MeasureMarker" + size).c_str(), BM_MeasureMarker, w, h);
  }
  return true;
}();

}  // namespace
