#pragma once
// The gesture mode of thesis §4.1.3, docs/MENUS.md. No ring. Holding the
// cross (grasper and scissors shafts crossing near the centre of the field of
// view) for gesture.crossHoldS switches to the augmented view: outside a
// central disc the field of view is four translucent labelled regions (MRI,
// CT, X-Ray, Exit); the grasper's tip kept in a region for regionDwellS
// selects it (SectorDwell: hysteresis, lost timeout, no repeat until the tip
// leaves). A category opens its newest scan; Exit closes it and returns to the
// plain view. Events: gesture (name "cross"), region_selected, scan_*.
#include <optional>

#include "app/interaction/menu.hpp"
#include "app/interaction/sector_dwell.hpp"

namespace ts::interaction {

// Where the two shafts cross, if they form the cross: both tools trusted with
// a known shaft direction, the shafts (rays from each tip along shaftDirPx)
// meeting at an angle of at least crossMinAngleDeg, at a point within
// crossNearCentreFrac·radius of the FOV centre.
std::optional<Eigen::Vector2d> crossPoint(const ToolSample& grasper, const ToolSample& scissors,
                                          const FovCircle& fov, const GestureParams& params);

class GestureMode final : public Menu {
 public:
  GestureMode(const MenuConfig& config, const FovCircle& fov, ScanNavigator& navigator);

  EventList update(const FrameInput& input) override;
  [[nodiscard]] MenuDraw draw() const override;

  [[nodiscard]] bool augmented() const { return augmented_; }
  [[nodiscard]] const ScanCursor& cursor() const { return cursor_; }

 private:
  [[nodiscard]] SectorLayout layout() const;
  [[nodiscard]] bool crossFormed(const FrameInput& input) const;
  void updatePlain(const FrameInput& input, EventList& events);
  void updateAugmented(const FrameInput& input, EventList& events);

  MenuConfig config_;
  FovCircle fov_;
  ScanCursor cursor_;
  SectorDwell dwell_;
  bool augmented_ = false;
  std::optional<double> crossSince_;        // first frame of the current hold
  std::optional<double> crossBrokenSince_;  // first frame of the hold without the cross
  double statusDeg_ = 0;                    // the status label sits at the selected region's angle
  double lastS_ = 0;
};

}  // namespace ts::interaction
