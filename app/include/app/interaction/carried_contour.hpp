#pragma once
// The viewer's closed contour and the cube that may carry it (thesis §5.3.4,
// fig. 5.4; issue 12 §3: "a closed 3D contour can be attached to the cube and
// then follows it"). The contour is the one ContourRefiner gives (the seed
// contour, or the snake's once refined). Key A toggles:
// - attach: the contour's 3D curve is kept in the cube's box coordinates
//   (AttachedContour), so moving, turning, resizing or deforming the cube
//   carries it; it is drawn as that 3D curve projected through the pinhole;
// - detach: the contour stays where the cube has taken it (camera mm), drawn
//   there; attaching again carries it from there.
// The label of a contour that has been carried gives its area on its own
// plane in mm² only: a pixel count measures the image, and the carried curve
// was not measured in this image.
//
// Events: contour_attached {points, area_mm2, centroid_mm, cube_centre_mm,
// cube_side_mm}; contour_detached {reason (key, reset), area_mm2, centroid_mm};
// warning {source: "contour", message} when A finds no closed contour.
#include <Eigen/Core>
#include <optional>
#include <string>

#include "app/interaction/attached_contour.hpp"
#include "app/interaction/contour_refiner.hpp"
#include "app/interaction/event.hpp"
#include "app/interaction/pinhole_projection.hpp"
#include "app/interaction/virtual_cube.hpp"

namespace ts::interaction {

// What the viewer draws: the closed polyline (px) and the area label centred at labelPx.
struct ContourOutline {
  Polyline2 px;
  std::string label;
  Eigen::Vector2d labelPx{0, 0};
};

class CarriedContour {
 public:
  explicit CarriedContour(PinholeProjection projection) : projection_(projection) {}

  // The contour as measured, replacing the one before (detached, no event: a new
  // contour closes only after a reset).
  void setContour(const MeasuredContour& contour);
  // No contour; a carried one is detached first (event reason "reset").
  EventList clear(const VirtualCube& cube, double tS);
  // Key A: attach when detached, detach when attached.
  EventList toggle(const VirtualCube& cube, double tS);
  // The cube was replaced (e.g. it took a scan's proportions): a carried contour keeps its
  // place in the camera frame and is carried by the new box from there.
  void rebase(const VirtualCube& from, const VirtualCube& to);

  [[nodiscard]] bool attached() const { return attached_.attached(); }
  [[nodiscard]] bool hasContour() const { return contour_.has_value(); }
  // The 3D curve now (camera mm, closed): carried by `cube` when attached; empty without a contour.
  [[nodiscard]] Polyline3 curveMm(const VirtualCube& cube) const;
  // What to draw; nullopt without a contour or when a carried point is behind the camera.
  [[nodiscard]] std::optional<ContourOutline> outline(const VirtualCube& cube) const;

 private:
  EventList detach(const VirtualCube& cube, double tS, const char* reason);

  PinholeProjection projection_;
  std::optional<MeasuredContour> contour_;  // where it lies while detached
  bool carried_ = false;                    // attached at least once since measured
  AttachedContour attached_;
};

}  // namespace ts::interaction
