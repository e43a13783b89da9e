#include "app/interaction/contour_refiner.hpp"

#include <cmath>

#include "app/interaction/event_rounding.hpp"
#include "app/interaction/snake_refinement.hpp"

namespace ts::interaction {

namespace {

// The snake on a copy of the frame, measured as the seed contour is (pixel count, area on the seeds' plane).
Result<MeasuredContour> refineOnFrame(const cv::Mat& frame, const cv::Mat& blind,
                                      const MeasuredContour& seedContour, const Polyline2& seedsPx,
                                      const Polyline3& seedsMm, const ContourRefineParams& p,
                                      const PinholeProjection& projection, cv::Size imageSize) {
  auto refined = refineSeedContour(frame, seedContour.px, seedsPx, p.snake, p.spacingPx, blind);
  if (!refined) return refined.error();
  MeasuredContour m;
  m.curve = "snake";
  m.px = std::move(refined->contour);
  m.iterations = refined->iterations;
  m.areaPx = cv::countNonZero(rasterizeContour(m.px, imageSize));
  // Without a camera or with degenerate seeds the snake has no 3D curve of its own: the seeds' one stays.
  if (auto lifted = liftToPlane(m.px, seedsMm, projection)) {
    m.mm = std::move(*lifted);
    m.areaMm2 = planarArea(m.mm, seedsMm);
  } else {
    m.mm = seedContour.mm;
    m.areaMm2 = seedContour.areaMm2;
  }
  return m;
}

}  // namespace

std::optional<ContourRefineMethod> contourRefineFromName(std::string_view name) {
  if (name == "snake") return ContourRefineMethod::Snake;
  if (name == "none") return ContourRefineMethod::None;
  return std::nullopt;
}

std::string_view contourRefineName(ContourRefineMethod method) {
  return method == ContourRefineMethod::Snake ? "snake" : "none";
}

ContourRefiner::ContourRefiner(ContourRefineParams params, PinholeProjection projection, cv::Size imageSize)
    : p_(std::move(params)), projection_(projection), imageSize_(imageSize) {}

ContourRefiner::~ContourRefiner() { reset(); }

void ContourRefiner::reset() {
  if (job_.valid()) job_.wait();
  job_ = {};
  current_.reset();
  closing_.reset();
}

void ContourRefiner::start(const SeedContour& closed, Event closing, const cv::Mat& frame,
                           const FrameInput& input) {
  reset();
  const ContourDrawing d = closed.drawing();
  MeasuredContour seedContour;
  seedContour.curve = closing.fields.value("join", std::string("spline"));
  seedContour.px = d.contourPx;
  seedContour.mm = d.curveMm;
  seedContour.areaPx = closed.areaPx();
  seedContour.areaMm2 = closed.areaMm2();
  current_ = seedContour;
  closing_ = std::move(closing);
  if (p_.method != ContourRefineMethod::Snake) return;
  Polyline2 seedsPx;
  Polyline3 seedsMm;
  for (const Seed& s : closed.seeds()) seedsPx.push_back(s.px), seedsMm.push_back(s.mm);
  // The frame is copied: the capture's buffers are reused for later frames.
  cv::Mat blind = instrumentMask(input, imageSize_, projection_, p_.instrumentDiameterMm);
  job_ = std::async(std::launch::async, [image = frame.clone(), blind = std::move(blind), seedContour,
                                         seedsPx = std::move(seedsPx), seedsMm = std::move(seedsMm), p = p_,
                                         projection = projection_, size = imageSize_] {
    return refineOnFrame(image, blind, seedContour, seedsPx, seedsMm, p, projection, size);
  });
}

EventList ContourRefiner::poll(double tS, bool wait) {
  if (!closing_) return {};
  if (!job_.valid()) return finish(tS, nullptr);  // not refined (method None)
  if (!wait && job_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return {};
  const Result<MeasuredContour> refined = job_.get();
  job_ = {};
  return finish(tS, &refined);
}

EventList ContourRefiner::finish(double tS, const Result<MeasuredContour>* refined) {
  EventList events;
  Event e = std::move(*closing_);
  closing_.reset();
  const double closedT = e.t;
  e.t = tS;
  if (refined && !*refined) {
    Event w{tS, "warning", {}};
    w.fields["source"] = "contour";
    w.fields["message"] = "snake: " + refined->message() + "; the seed contour is kept";
    events.push_back(std::move(w));
  }
  if (!refined || !*refined) {
    e.fields["curve"] = current_->curve;
    events.push_back(std::move(e));
    return events;
  }
  const MeasuredContour initial = *current_;
  current_ = **refined;
  e.fields["area_px"] = current_->areaPx;
  e.fields["area_mm2"] = roundToStep(current_->areaMm2, 0.1);
  e.fields["curve"] = current_->curve;
  e.fields["initial_area_px"] = initial.areaPx;
  e.fields["initial_area_mm2"] = roundToStep(initial.areaMm2, 0.1);
  e.fields["iterations"] = current_->iterations;
  e.fields["closed_t"] = roundToStep(closedT, 0.001);
  events.push_back(std::move(e));
  return events;
}

}  // namespace ts::interaction
