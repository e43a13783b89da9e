#pragma once
// Contour mode (thesis §3.2.1, §3.4; issue 12 §2): the pointer tool's tip
// becomes a seed on each button-1 click, button 2 removes the last seed, and
// holding button 1 for holdToCloseS with ≥ minSeedsToClose seeds (or close(),
// the menu action) closes the contour through the seeds.
//
// A click's seed is the tip where the press began (the tool must be trusted
// on that frame). It shows at once as a provisional "+", and is committed,
// with its seed_added event, when the button is released before the hold
// time. A press held to closing never becomes a seed: the hold that closes
// leaves no stray seed and no add/remove pair in the log. A lost link reads
// as a release. Once closed, the buttons do nothing until reset().
//
// Events: seed_added {seeds, u, v, x, y, z}, seed_removed {seeds},
// contour_closed {seeds, join, area_px, area_mm2, trigger}.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/interaction/contour_metrics.hpp"
#include "app/interaction/event.hpp"
#include "app/interaction/frame_input.hpp"

namespace ts::interaction {

enum class ContourJoin { Spline, Polygon };  // fig. 3.3.a / fig. 3.3.b

struct SeedContourParams {
  std::string pointerTool = "grasper";  // tools.toml name of the tool whose tip places seeds
  double holdToCloseS = 1.0;            // button-1 hold that closes the contour
  int minSeedsToClose = 4;
  double minSeedSeparationPx = 2.0;  // a click closer than this to the last seed is ignored
  double contourSpacingPx = 1.0;     // dense sampling of the closed contour (image and 3D)
  ContourJoin join = ContourJoin::Spline;
  cv::Size imageSize{640, 480};  // for the pixel count (thesis §3.3.1)
};

struct Seed {
  Eigen::Vector2d px{0, 0};     // tip in the image
  Eigen::Vector3d mm{0, 0, 0};  // tip in the camera frame
};

// What the viewer draws: "+" at each seed (the provisional one dimmer), and
// once closed the contour as an anti-aliased closed polyline, the 3D curve
// through the 3D seeds, and the area label centred at labelPx.
struct ContourDrawing {
  std::vector<Eigen::Vector2d> seedsPx;
  std::optional<Eigen::Vector2d> provisionalSeedPx;
  Polyline2 contourPx;  // empty until closed; closed (last joins first)
  Polyline3 curveMm;    // empty until closed; closed
  std::string label;    // e.g. "23479 px  1234.5 mm²"; empty until closed
  Eigen::Vector2d labelPx{0, 0};
};

class SeedContour {
 public:
  explicit SeedContour(SeedContourParams params = {});

  // One frame: returns the events of this frame, in order.
  EventList update(const FrameInput& frame);
  // The menu's "close contour": closes if ≥ 3 committed seeds (the spline's
  // minimum; the hold asks for minSeedsToClose). Empty when it cannot close.
  EventList close(double tS);
  void reset();

  [[nodiscard]] bool closed() const { return closed_; }
  [[nodiscard]] const std::vector<Seed>& seeds() const { return seeds_; }
  [[nodiscard]] double areaPx() const { return areaPx_; }
  [[nodiscard]] double areaMm2() const { return areaMm2_; }
  [[nodiscard]] ContourDrawing drawing() const;

 private:
  EventList closeNow(double tS, const char* trigger);

  SeedContourParams p_;
  std::vector<Seed> seeds_;
  std::optional<Seed> pending_;  // seed of the press in progress
  bool pressed1_ = false, pressed2_ = false, holdSpent_ = false;
  double pressStartS_ = 0;
  bool closed_ = false;
  Polyline2 contourPx_;
  Polyline3 curveMm_;
  double areaPx_ = 0, areaMm2_ = 0;
};

}  // namespace ts::interaction
