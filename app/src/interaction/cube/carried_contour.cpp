#include "app/interaction/carried_contour.hpp"

#include <cmath>
#include <cstdio>

#include "app/interaction/event_rounding.hpp"

namespace ts::interaction {

namespace {

constexpr double kEventMmResolution = 0.01;  // centroids and sides in the event log
constexpr double kAreaResolution = 0.1;      // mm², as contour_closed

nlohmann::ordered_json mmArray(const Eigen::Vector3d& p) {
  return {roundToStep(p.x(), kEventMmResolution), roundToStep(p.y(), kEventMmResolution),
          roundToStep(p.z(), kEventMmResolution)};
}

Eigen::Vector3d meanOf(const Polyline3& curve) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : curve) sum += p;
  return curve.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(curve.size()));
}

// The fields both events share: the curve's area on its own best-fit plane and its centroid.
void describeCurve(Event& e, const Polyline3& curve) {
  e.fields["area_mm2"] = roundToStep(planarArea(curve, curve), kAreaResolution);
  e.fields["centroid_mm"] = mmArray(meanOf(curve));
}

}  // namespace

void CarriedContour::setContour(const MeasuredContour& contour) {
  attached_.detach();
  contour_ = contour;
  carried_ = false;
}

EventList CarriedContour::clear(const VirtualCube& cube, double tS) {
  EventList events = attached() ? detach(cube, tS, "reset") : EventList{};
  contour_.reset();
  carried_ = false;
  return events;
}

EventList CarriedContour::toggle(const VirtualCube& cube, double tS) {
  if (attached()) return detach(cube, tS, "key");
  if (!contour_ || !attached_.attach(contour_->mm, cube)) {
    Event w{tS, "warning", {}};
    w.fields["source"] = "contour";
    w.fields["message"] = "nothing to attach: no closed contour";
    return {std::move(w)};
  }
  carried_ = true;
  Event e{tS, "contour_attached", {}};
  e.fields["points"] = contour_->mm.size();
  describeCurve(e, contour_->mm);
  e.fields["cube_centre_mm"] = mmArray(cube.centre());
  e.fields["cube_side_mm"] = roundToStep(cube.sideMm(), kEventMmResolution);
  return {std::move(e)};
}

EventList CarriedContour::detach(const VirtualCube& cube, double tS, const char* reason) {
  // The contour stays where the cube took it: its 3D curve there, and that curve's image.
  contour_->mm = attached_.curveMm(cube);
  if (auto px = attached_.contourPx(cube, projection_)) contour_->px = std::move(*px);
  attached_.detach();
  Event e{tS, "contour_detached", {}};
  e.fields["reason"] = reason;
  describeCurve(e, contour_->mm);
  return {std::move(e)};
}

void CarriedContour::rebase(const VirtualCube& from, const VirtualCube& to) {
  if (attached()) attached_.attach(attached_.curveMm(from), to);
}

Polyline3 CarriedContour::curveMm(const VirtualCube& cube) const {
  if (attached()) return attached_.curveMm(cube);
  return contour_ ? contour_->mm : Polyline3{};
}

std::optional<ContourOutline> CarriedContour::outline(const VirtualCube& cube) const {
  if (!contour_) return std::nullopt;
  ContourOutline o;
  char buf[96];
  if (attached()) {
    auto px = attached_.contourPx(cube, projection_);
    if (!px) return std::nullopt;
    o.px = std::move(*px);
    const Polyline3 curve = attached_.curveMm(cube);
    std::snprintf(buf, sizeof buf, "%.1f mm\u00b2", planarArea(curve, curve));
  } else {
    o.px = contour_->px;
    if (carried_)
      std::snprintf(buf, sizeof buf, "%.1f mm\u00b2", planarArea(contour_->mm, contour_->mm));
    else
      std::snprintf(buf, sizeof buf, "%.0f px  %.1f mm\u00b2", contour_->areaPx, contour_->areaMm2);
  }
  o.label = buf;
  o.labelPx = centroid(o.px);
  return o;
}

}  // namespace ts::interaction
