#pragma once
// The contour the viewer keeps once the seed contour closes (issue 12 §2 in
// `toolsight view`): the seed contour refined by the snake on the video frame
// it closed on (snake_refinement.hpp, the path `toolsight contour --refine
// snake` takes), the job run on a worker so the display never waits on it.
// Until the job ends, the seed contour (spline or polygon) is the current one
// and is drawn; when it ends, the snake's curve replaces it.
//
// One contour_closed event per contour, written when its final curve is known,
// its area_px / area_mm2 those of that curve (the one the user ends up with and
// the session report counts), `curve` naming it. Lock-step sessions wait for the
// job on the frame the contour closed, so their log and frames are the same
// every run; a live viewer takes the result on the first frame after it is ready
// (closed_t then says when the contour was closed).
//
// Event: contour_closed {seeds, join, area_px, area_mm2, trigger, curve}, and
// with curve "snake" also {initial_area_px, initial_area_mm2 (the seed
// contour's), iterations, closed_t}; a failed snake is a warning {source: "contour", message} and the
// contour_closed of the seed contour.
#include <future>
#include <optional>
#include <string>

#include "app/interaction/active_contour.hpp"
#include "app/interaction/contour_metrics.hpp"
#include "app/interaction/event.hpp"
#include "app/interaction/pinhole_projection.hpp"
#include "app/interaction/seed_contour.hpp"
#include "core/result.hpp"

namespace ts::interaction {

enum class ContourRefineMethod { None, Snake };

struct ContourRefineParams {
  ContourRefineMethod method = ContourRefineMethod::Snake;
  ActiveContourParams snake;  // the snake's weights (docs/CONTOUR.md)
  double spacingPx = 1.0;     // the refined curve's sampling (as SeedContourParams::contourSpacingPx)
  // The tools' diameter (mm): their shafts carry no edge force (instrumentMask); 0: not masked.
  double instrumentDiameterMm = 0;
};

// A closed contour as measured: its image curve (dense, closed), its 3D curve
// in camera mm (the seeds' spline, or the image curve lifted onto the seeds'
// best-fit plane), the pixel count and the area on that plane.
struct MeasuredContour {
  std::string curve;  // "spline", "polygon" or "snake"
  Polyline2 px;
  Polyline3 mm;
  double areaPx = 0, areaMm2 = 0;
  int iterations = 0;  // the snake's steps (0 for the seed contour)
};

class ContourRefiner {
 public:
  ContourRefiner(ContourRefineParams params, PinholeProjection projection, cv::Size imageSize);
  ~ContourRefiner();  // waits for a job in flight (at most one snake run)
  ContourRefiner(const ContourRefiner&) = delete;
  ContourRefiner& operator=(const ContourRefiner&) = delete;

  // `closed` has just closed on `frame` (8-bit BGR or grey, of imageSize), `closing`
  // its contour_closed event, `input` the tools seen on that frame (their shafts masked).
  // Replaces any contour before (a job in flight is waited for and dropped). With method
  // None the contour is final at once.
  void start(const SeedContour& closed, Event closing, const cv::Mat& frame, const FrameInput& input = {});
  // Every frame: the final events (contour_closed, after a warning when the snake failed),
  // once, on the first frame the job has ended on, or at once with `wait`.
  EventList poll(double tS, bool wait);
  [[nodiscard]] bool pending() const { return job_.valid(); }
  // The contour to draw and to attach: the seed contour while refining, then the final one.
  [[nodiscard]] const std::optional<MeasuredContour>& current() const { return current_; }
  void reset();

 private:
  // refined: the job's result; nullptr when there was no job (method None).
  EventList finish(double tS, const Result<MeasuredContour>* refined);

  ContourRefineParams p_;
  PinholeProjection projection_;
  cv::Size imageSize_;
  std::optional<MeasuredContour> current_;
  std::optional<Event> closing_;  // held back while the job runs (method None: written by the first poll)
  std::future<Result<MeasuredContour>> job_;
};

// "snake" | "none", or nullopt.
std::optional<ContourRefineMethod> contourRefineFromName(std::string_view name);
std::string_view contourRefineName(ContourRefineMethod method);

}  // namespace ts::interaction
