#include "app/interaction/tool_gesture.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "app/interaction/plane_cross.hpp"

namespace ts::interaction {

namespace {

constexpr double kMinSine = 1e-6;  // shafts closer to parallel have no crossing

bool usable(const ToolObservation& t) { return t.present && t.pxPerMm > 0 && t.shaftDirPx.norm() > 0.5; }

bool open(const ToolObservation& t, const ToolGestureParams& p) {
  return t.jawSpread && *t.jawSpread > p.openJawSpread;
}

}  // namespace

std::string_view toolGestureName(ToolGesture g) {
  switch (g) {
    case ToolGesture::None:
      return "none";
    case ToolGesture::OpenGraspers:
      return "open graspers";
    case ToolGesture::ClosedGraspers:
      return "closed graspers";
    case ToolGesture::OpenScissors:
      return "open scissors";
    case ToolGesture::ClosedScissors:
      return "closed scissors";
    case ToolGesture::Cross:
      return "cross";
    case ToolGesture::Triangle:
      return "triangle";
    case ToolGesture::DoubleTriangle:
      return "double triangle";
  }
  return "none";
}

const std::array<ToolGesture, kToolGestureCount>& allToolGestures() {
  static const std::array<ToolGesture, kToolGestureCount> all{
      ToolGesture::None,         ToolGesture::OpenGraspers,   ToolGesture::ClosedGraspers,
      ToolGesture::OpenScissors, ToolGesture::ClosedScissors, ToolGesture::Cross,
      ToolGesture::Triangle,     ToolGesture::DoubleTriangle};
  return all;
}

ShaftPair shaftPair(const ToolObservation& grasper, const ToolObservation& scissors) {
  ShaftPair out;
  const Eigen::Vector2d dg = grasper.shaftDirPx.normalized(), ds = scissors.shaftDirPx.normalized();
  const double sine = crossZ(dg, ds);
  if (std::abs(sine) < kMinSine || grasper.pxPerMm <= 0 || scissors.pxPerMm <= 0) return out;
  // grasper.tip + a·dg = scissors.tip + b·ds.
  const Eigen::Vector2d w = scissors.tipPx - grasper.tipPx;
  const double a = crossZ(w, ds) / sine, b = crossZ(w, dg) / sine;
  out.crossing = true;
  out.angleDeg = std::asin(std::min(1.0, std::abs(sine))) * 180.0 / std::numbers::pi;
  out.alongGrasper = a / grasper.pxPerMm;
  out.alongScissors = b / scissors.pxPerMm;
  out.pointPx = grasper.tipPx + a * dg;
  return out;
}

ToolGesture classifyToolGesture(const ToolObservation& grasper, const ToolObservation& scissors,
                                const ToolGestureParams& params) {
  const bool g = usable(grasper), s = usable(scissors);
  if (g && !s) return open(grasper, params) ? ToolGesture::OpenGraspers : ToolGesture::ClosedGraspers;
  if (s && !g) return open(scissors, params) ? ToolGesture::OpenScissors : ToolGesture::ClosedScissors;
  if (!g) return ToolGesture::None;
  const ShaftPair pair = shaftPair(grasper, scissors);
  if (!pair.crossing || pair.angleDeg < params.minPairAngleDeg) return ToolGesture::None;
  const auto ahead = [&params](double along) {
    return along < params.crossMinBehindMm && along >= params.triangleMaxAheadMm;
  };
  if (pair.alongGrasper >= params.crossMinBehindMm && pair.alongScissors >= params.crossMinBehindMm)
    return ToolGesture::Cross;
  if (!ahead(pair.alongGrasper) || !ahead(pair.alongScissors)) return ToolGesture::None;
  return meanAlongMm(pair) >= params.doubleTriangleAheadMm ? ToolGesture::DoubleTriangle
                                                           : ToolGesture::Triangle;
}

double meanAlongMm(const ShaftPair& pair) { return 0.5 * (pair.alongGrasper + pair.alongScissors); }

double fitThreshold(const std::vector<double>& below, const std::vector<double>& above, double fallback) {
  if (below.empty() || above.empty()) return fallback;
  std::vector<std::pair<double, bool>> v;  // value, meant above
  for (double c : below) v.emplace_back(c, false);
  for (double o : above) v.emplace_back(o, true);
  std::sort(v.begin(), v.end());
  // Threshold between v[i-1] and v[i]: errors = "above" ones at or below + "below" ones above.
  std::size_t openBelow = 0, closedAbove = below.size();
  std::size_t bestErrors = v.size() + 1;
  double best = fallback, bestGap = -1;
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (v[i - 1].second)
      ++openBelow;
    else
      --closedAbove;
    const std::size_t errors = openBelow + closedAbove;
    const double gap = v[i].first - v[i - 1].first;
    if (errors < bestErrors || (errors == bestErrors && gap > bestGap)) {
      bestErrors = errors;
      bestGap = gap;
      best = 0.5 * (v[i].first + v[i - 1].first);
    }
  }
  return best;
}

}  // namespace ts::interaction
