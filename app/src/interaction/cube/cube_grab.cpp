#include "app/interaction/cube_grab.hpp"

#include <cmath>
#include <utility>
#include <vector>

#include "app/interaction/event_rounding.hpp"

namespace ts::interaction {
namespace {

// Resolution of the poses in the event log.
constexpr double kPoseMmResolution = 1e-3;
constexpr double kQuaternionResolution = 1e-6;

nlohmann::ordered_json roundedArray(const Eigen::VectorXd& v, double resolution) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(roundToStep(v[i], resolution));
  return a;
}

std::vector<CubePoint> grabbablePoints(bool edgeHandles) {
  std::vector<CubePoint> points{{CubePoint::Kind::Centre, 0}};
  for (int i = 0; i < VirtualCube::kCorners; ++i) points.push_back({CubePoint::Kind::Corner, i});
  if (edgeHandles)
    for (int k = 0; k < VirtualCube::kEdges; ++k) points.push_back({CubePoint::Kind::EdgeMidpoint, k});
  return points;
}

}  // namespace

CubeGrab::CubeGrab(std::string pointerTool, const PinholeProjection& projection, const CubeGrabParams& params,
                   const VirtualCube& cube)
    : pointerTool_(std::move(pointerTool)), projection_(projection), params_(params), cube_(cube) {}

std::optional<CubePoint> CubeGrab::grabbed() const {
  if (!grab_) return std::nullopt;
  return grab_->point;
}

std::optional<CubePoint> CubeGrab::pointNear(const ToolSample& tip) const {
  // The nearest point within the 3D radius; failing that, the nearest within the image radius.
  const std::optional<Eigen::Vector2d> tipPx = projection_.project(tip.tipMm);
  std::optional<CubePoint> best3d, bestPx;
  double best3dMm = params_.grabRadiusMm, bestPxDist = params_.grabRadiusPx;
  for (const CubePoint& p : grabbablePoints(params_.edgeHandles)) {
    const Eigen::Vector3d at = p.on(cube_);
    const double mm = (at - tip.tipMm).norm();
    if (mm <= best3dMm) {
      best3dMm = mm;
      best3d = p;
    }
    const std::optional<Eigen::Vector2d> px = projection_.project(at);
    if (!tipPx || !px) continue;
    const double dPx = (*px - *tipPx).norm();
    if (dPx <= bestPxDist) {
      bestPxDist = dPx;
      bestPx = p;
    }
  }
  return best3d ? best3d : bestPx;
}

Event CubeGrab::released(double tS, const std::string& reason) const {
  Event e{tS, "cube_released", {}};
  e.fields["tool"] = pointerTool_;
  e.fields["point"] = grab_->point.kindName();
  e.fields["index"] = grab_->point.index;
  e.fields["reason"] = reason;
  e.fields["centre_mm"] = roundedArray(cube_.centre(), kPoseMmResolution);
  const Eigen::Quaterniond& q = cube_.rotation();
  e.fields["rotation_wxyz"] =
      roundedArray(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()), kQuaternionResolution);
  e.fields["side_mm"] = roundToStep(cube_.sideMm(), kPoseMmResolution);
  e.fields["axes_mm"] = roundedArray(cube_.axisLengthsMm(), kPoseMmResolution);
  return e;
}

EventList CubeGrab::update(const FrameInput& frame) {
  EventList events;
  const ToolSample* tool = frame.tool(pointerTool_);
  const bool toolOk = tool != nullptr && tool->trusted;
  const bool button1 = frame.buttons.linkOk && frame.buttons.button1;
  const bool pressed = button1 && !button1Before_;
  button1Before_ = button1;

  if (grab_) {
    if (toolOk) {
      grab_->toolLostSinceS.reset();
    } else if (!grab_->toolLostSinceS) {
      grab_->toolLostSinceS = frame.tS;
    }
    const bool toolGone = !toolOk && frame.tS - *grab_->toolLostSinceS > params_.lostTimeoutS + kTimeEpsilonS;
    const char* reason = !frame.buttons.linkOk ? "link_lost"
                         : !button1            ? "button_released"
                         : toolGone            ? "tool_lost"
                                               : nullptr;
    if (reason == nullptr && !toolOk) {  // a short gap: the cube holds still
      hovered_ = grab_->point;
      return events;
    }
    if (reason == nullptr) {
      const CubeMotion motion =
          moveGrabbed(grab_->atGrab, grab_->point, tool->tipMm + grab_->tipToPoint, params_.limits);
      if (motion.cube) cube_ = *motion.cube;
      if (!motion.warning.empty() && grab_->warned.insert(motion.warning).second) {
        Event w{frame.tS, "warning", {}};
        w.fields["source"] = "cube";
        w.fields["message"] = motion.warning;
        events.push_back(w);
      }
      hovered_ = grab_->point;
      return events;
    }
    events.push_back(released(frame.tS, reason));
    grab_.reset();
  }

  hovered_ = toolOk && frame.buttons.linkOk ? pointNear(*tool) : std::nullopt;
  if (hovered_ && pressed) {
    grab_ = Grab{*hovered_, cube_, hovered_->on(cube_) - tool->tipMm, {}, std::nullopt};
    Event e{frame.tS, "cube_grabbed", {}};
    e.fields["tool"] = pointerTool_;
    e.fields["point"] = hovered_->kindName();
    e.fields["index"] = hovered_->index;
    e.fields["motion"] = hovered_->motionName();
    events.push_back(e);
  }
  return events;
}

EventList CubeGrab::setCube(const VirtualCube& cube, double tS) {
  EventList events;
  if (grab_) {
    cube_ = cube;
    events.push_back(released(tS, "replaced"));
    grab_.reset();
  }
  cube_ = cube;
  hovered_.reset();
  return events;
}

CubeDraw CubeGrab::draw(const CubeDrawParams& params) const {
  return cubeDraw(cube_, hovered_, grabbed(), params);
}

}  // namespace ts::interaction
