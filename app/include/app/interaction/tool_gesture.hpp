#pragma once
// Tool-gesture recognition (thesis §4.1.1-4.1.2, table 4.1; docs/MENUS.md
// "Gestures"). Explicit geometry on the tools' image features: per tool the
// strip centre ("tip"), the shaft's image direction and scale (px per mm of
// shaft along it, from the tracked 3-D axis: lengths in mm hold at every depth
// and tilt) and the measured jaw spread; per pair the shafts' crossing point,
// where it lies along each shaft (mm), and the angle between them. Two learned numbers, the jaw
// spread separating open from closed and the crossing position separating the triangle from the
// double triangle, are fitted on a training set (fitThreshold).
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
  // Triangle and double triangle: the crossing ahead of crossMinBehindMm but not further ahead
  // than this on either shaft (the jaw ends, 13 mm ahead of each strip centre, meet).
  double triangleMaxAheadMm = -17;
  // Between those, the mean of the two crossing positions splits the double triangle (the
  // jaws cross each other: a 10 mm jaw hinges 3 mm ahead of the strip centre) from the
  // triangle (the jaw ends meet). The mean, as a strip partly hidden by the other tool's
  // jaws reads one position too far ahead. fitThreshold replaces it (training set).
  double doubleTriangleAheadMm = -10.3;
  // Jaw spread above which a lone tool's jaws count as open; fitThreshold replaces it.
  double openJawSpread = 1.1;
};

// The mean of the crossing's two positions along the shafts, mm (the triangle split).
double meanAlongMm(const ShaftPair& pair);

// The gesture of one frame from the grasper's and the scissors' observations.
ToolGesture classifyToolGesture(const ToolObservation& grasper, const ToolObservation& scissors,
                                const ToolGestureParams& params);

// A threshold fitted on a training set (the jaw spread between closed and open jaws,
// the mean crossing position between triangle and double triangle): the midpoint
// between two neighbouring sorted values with the fewest training errors (ties: the
// widest gap), `below` meant to lie under it, `above` over it. Either empty: `fallback`.
double fitThreshold(const std::vector<double>& below, const std::vector<double>& above, double fallback);

}  // namespace ts::interaction
