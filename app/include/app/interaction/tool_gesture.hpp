#pragma once
// Tool-gesture recognition (thesis §4.1.1-4.1.2, table 4.1; docs/MENUS.md
// "Gestures"). Explicit geometry on the tools' image features: per tool the
// strip centre ("tip"), the shaft's image direction and scale (px per mm of
// shaft along it, from the tracked 3-D axis: lengths in mm hold at every depth
// and tilt) and the measured jaw spread; per pair the shafts' crossing point,
// where it lies along each shaft (mm), and the angle between them. One learned number, the jaw spread
// separating open from closed, is fitted on a training set (fitJawThreshold).
//
// The gestures (thesis fig. 4.2, as this module defines them):
//  - open / closed graspers, open / closed scissors: that tool alone in view,
//    jaws open or closed;
//  - cross: the two shafts cross well behind both tips (an X: both tools reach
//    past the crossing);
//  - triangle: the two instruments' jaw ends meet (a Λ: the shafts and the
//    meeting point make a triangle with the image border);
//  - double triangle: the jaws cross each other near the hinges (a small
//    triangle beyond the crossing, the large one behind it).
// Two tools in view that form none of the three: None.
#include <Eigen/Core>
#include <array>
#include <optional>
#include <string_view>
#include <vector>

namespace ts::interaction {

enum class ToolGesture {
  None,
  OpenGraspers,
  ClosedGraspers,
  OpenScissors,
  ClosedScissors,
  Cross,
  Triangle,
  DoubleTriangle,
};
constexpr std::size_t kToolGestureCount = 8;
// "none", "open graspers", ..., "double triangle" (table 4.1's wording).
std::string_view toolGestureName(ToolGesture g);
// Every gesture in enum order (None first).
const std::array<ToolGesture, kToolGestureCount>& allToolGestures();

// One tool as the image shows it (the tracker's state plus the jaw measurement).
struct ToolObservation {
  bool present = false;              // tracked in this frame
  Eigen::Vector2d tipPx{0, 0};       // strip centre, px
  Eigen::Vector2d shaftDirPx{0, 0};  // unit image direction from the tip towards the entry
  double pxPerMm = 0;  // image length of 1 mm of shaft over the jaws, ahead of the tip (> 0 when present)
  std::optional<double> jawSpread;  // jaw extent across the shaft / breadth (vision::measureJawSpread)
  // Seen in the image (strip blob and grey shaft) without the tracker's 3-D measurement:
  // pxPerMm is then an estimate from the shaft's breadth, not its tracked axis.
  bool imageOnly = false;
};

// Where the two shafts' image lines cross, in mm along each tool's shaft from
// its tip (+: behind the tip, towards the entry; -: ahead, over the jaws), and
// the angle between them.
struct ShaftPair {
  bool crossing = false;          // false: (near) parallel, the rest is meaningless
  double angleDeg = 0;            // 0..90, between the two shaft lines
  double alongGrasper = 0;        // crossing position on the grasper's shaft, mm
  double alongScissors = 0;       // the same on the scissors' shaft
  Eigen::Vector2d pointPx{0, 0};  // the crossing
};
ShaftPair shaftPair(const ToolObservation& grasper, const ToolObservation& scissors);

struct ToolGestureParams {
  // Shafts closer to parallel than this form no pair gesture (§4.1.3 uses 30° for the cross).
  double minPairAngleDeg = 25;
  // Cross: the crossing at least this far behind both strips (the tips reach past it).
  double crossMinBehindMm = 8;
  // Double triangle: the crossing from this far ahead of both strips (over the jaws: a
  // 10 mm jaw hinges 3 mm ahead of the strip centre) up to crossMinBehindMm.
  double doubleTriangleAheadMm = -10.3;
  // Triangle: the crossing beyond doubleTriangleAheadMm but not further ahead than this:
  // the two jaw ends (13 mm ahead of each strip centre) meet.
  double triangleMaxAheadMm = -17;
  // Jaw spread above which the jaws count as open; fitJawThreshold replaces it.
  double openJawSpread = 1.1;
};

// The gesture of one frame from the grasper's and the scissors' observations.
ToolGesture classifyToolGesture(const ToolObservation& grasper, const ToolObservation& scissors,
                                const ToolGestureParams& params);

// The open/closed threshold on jaw spread fitted on a training set: the midpoint
// between two neighbouring sorted spreads with the fewest training errors (ties:
// the widest gap). Either input empty: `fallback`.
double fitJawThreshold(const std::vector<double>& closedSpreads, const std::vector<double>& openSpreads,
                       double fallback);

}  // namespace ts::interaction
