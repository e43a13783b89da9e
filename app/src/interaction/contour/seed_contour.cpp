#include "app/interaction/seed_contour.hpp"

#include <cmath>
#include <cstdio>

#include "app/interaction/closed_spline.hpp"
#include "app/interaction/event_rounding.hpp"

namespace ts::interaction {

namespace {

constexpr int kMinSplineSeeds = 3;

}  // namespace

SeedContour::SeedContour(SeedContourParams params) : p_(std::move(params)) {}

void SeedContour::reset() {
  const SeedContourParams p = p_;
  *this = SeedContour(p);
}

EventList SeedContour::update(const FrameInput& frame) {
  EventList events;
  const bool b1 = frame.buttons.linkOk && frame.buttons.button1;
  const bool b2 = frame.buttons.linkOk && frame.buttons.button2;
  if (closed_) {
    pressed1_ = b1, pressed2_ = b2;
    return events;
  }
  if (b1 && !pressed1_) {
    pressStartS_ = frame.tS;
    holdSpent_ = false;
    pending_.reset();
    const ToolSample* tool = frame.tool(p_.pointerTool);
    if (tool != nullptr && tool->trusted &&
        (seeds_.empty() || (tool->tipPx - seeds_.back().px).norm() >= p_.minSeedSeparationPx))
      pending_ = Seed{tool->tipPx, tool->tipMm};
  }
  if (b1 && !holdSpent_ && frame.tS - pressStartS_ >= p_.holdToCloseS) {
    holdSpent_ = true;  // one hold, one attempt
    if (static_cast<int>(seeds_.size()) >= p_.minSeedsToClose) {
      pending_.reset();
      EventList closing = closeNow(frame.tS, "hold");
      pressed1_ = b1, pressed2_ = b2;
      return closing;
    }
  }
  if (!b1 && pressed1_ && pending_) {
    seeds_.push_back(*pending_);
    pending_.reset();
    Event e{frame.tS, "seed_added", {}};
    const Seed& s = seeds_.back();
    e.fields["seeds"] = seeds_.size();
    e.fields["u"] = roundToStep(s.px.x(), 0.01);
    e.fields["v"] = roundToStep(s.px.y(), 0.01);
    e.fields["x"] = roundToStep(s.mm.x(), 0.01);
    e.fields["y"] = roundToStep(s.mm.y(), 0.01);
    e.fields["z"] = roundToStep(s.mm.z(), 0.01);
    events.push_back(std::move(e));
  }
  if (b2 && !pressed2_ && !seeds_.empty()) {
    seeds_.pop_back();
    Event e{frame.tS, "seed_removed", {}};
    e.fields["seeds"] = seeds_.size();
    events.push_back(std::move(e));
  }
  pressed1_ = b1, pressed2_ = b2;
  return events;
}

EventList SeedContour::close(double tS) {
  if (closed_ || static_cast<int>(seeds_.size()) < kMinSplineSeeds) return {};
  pending_.reset();
  return closeNow(tS, "menu");
}

EventList SeedContour::closeNow(double tS, const char* trigger) {
  Polyline2 px;
  Polyline3 mm;
  for (const Seed& s : seeds_) px.push_back(s.px), mm.push_back(s.mm);
  if (p_.join == ContourJoin::Spline) {
    const auto s2 = ClosedSpline2::fit(px, p_.minSeedSeparationPx * 0.5);
    const auto s3 = ClosedSpline3::fit(mm);
    if (!s2 || !s3) return {};  // first and last seed coincide: stay open
    contourPx_ = s2->sampleBySpacing(p_.contourSpacingPx);
    // The same parameter samples in 3D, so both curves pass the seeds together.
    curveMm_ = s3->sample(contourPx_.size());
  } else {
    contourPx_ = sampleClosedPolygon(px, p_.contourSpacingPx);
    curveMm_ = mm;
  }
  closed_ = true;
  areaPx_ = cv::countNonZero(rasterizeContour(contourPx_, p_.imageSize));
  areaMm2_ = planarArea(curveMm_, mm);
  Event e{tS, "contour_closed", {}};
  e.fields["seeds"] = seeds_.size();
  e.fields["join"] = p_.join == ContourJoin::Spline ? "spline" : "polygon";
  e.fields["area_px"] = areaPx_;
  e.fields["area_mm2"] = roundToStep(areaMm2_, 0.1);
  e.fields["trigger"] = trigger;
  return {std::move(e)};
}

ContourDrawing SeedContour::drawing() const {
  ContourDrawing d;
  for (const Seed& s : seeds_) d.seedsPx.push_back(s.px);
  if (pending_) d.provisionalSeedPx = pending_->px;
  if (!closed_) return d;
  d.contourPx = contourPx_;
  d.curveMm = curveMm_;
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.0f px  %.1f mm\u00b2", areaPx_, areaMm2_);
  d.label = buf;
  d.labelPx = centroid(contourPx_);
  return d;
}

}  // namespace ts::interaction
