#include "app/interaction/gesture_mode.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include "app/interaction/plane_cross.hpp"

namespace ts::interaction {

namespace {

constexpr double kMinShaftDirNorm = 1e-9;  // shaftDirPx shorter than this is "unknown"

}  // namespace

std::optional<Eigen::Vector2d> crossPoint(const ToolSample& grasper, const ToolSample& scissors,
                                          const FovCircle& fov, const GestureParams& params) {
  if (!grasper.trusted || !scissors.trusted) return std::nullopt;
  if (grasper.shaftDirPx.norm() < kMinShaftDirNorm || scissors.shaftDirPx.norm() < kMinShaftDirNorm)
    return std::nullopt;
  const Eigen::Vector2d dg = grasper.shaftDirPx.normalized();
  const Eigen::Vector2d ds = scissors.shaftDirPx.normalized();
  const double sinAngle = crossZ(dg, ds);  // sine of the angle between the shafts
  if (std::abs(sinAngle) < std::sin(params.crossMinAngleDeg * std::numbers::pi / 180.0)) return std::nullopt;
  // grasper.tip + a·dg = scissors.tip + b·ds, both a and b ≥ 0: on the shafts, not beyond the tips.
  const Eigen::Vector2d w = scissors.tipPx - grasper.tipPx;
  const double a = crossZ(w, ds) / sinAngle;
  const double b = crossZ(w, dg) / sinAngle;
  if (a < 0 || b < 0) return std::nullopt;
  const Eigen::Vector2d p = grasper.tipPx + a * dg;
  if ((p - fov.centre).norm() > params.crossNearCentreFrac * fov.radius) return std::nullopt;
  return p;
}

GestureMode::GestureMode(const MenuConfig& config, const FovCircle& fov, ScanNavigator& navigator)
    : config_(config), fov_(fov), cursor_(navigator), dwell_(sectorDwellParams(config)) {
  assert(!config_.gesture.regions.items.empty());
}

SectorLayout GestureMode::layout() const {
  const SectorRing& regions = config_.gesture.regions;
  return SectorLayout(regions.items.size(), regions.firstCentreDeg,
                      config_.gesture.centralDiscFrac * fov_.radius, SectorLayout::kUnbounded);
}

bool GestureMode::crossFormed(const FrameInput& input) const {
  const ToolSample* grasper = pointerSample(input, config_);
  const ToolSample* scissors = input.toolWithRole(config_.gesture.scissorsRole);
  if (!grasper || !scissors || !crossPoint(*grasper, *scissors, fov_, config_.gesture)) return false;
  if (grasper->shaftPxPerMm <= 0 || scissors->shaftPxPerMm <= 0)
    return true;  // no scale: the shaft geometry alone
  const auto observation = [](const ToolSample& t) {
    return ToolObservation{true, t.tipPx, t.shaftDirPx, t.shaftPxPerMm, std::nullopt};
  };
  return classifyToolGesture(observation(*grasper), observation(*scissors), config_.gesture.recognition) ==
         ToolGesture::Cross;
}

EventList GestureMode::update(const FrameInput& input) {
  EventList events;
  lastS_ = input.tS;
  if (augmented_)
    updateAugmented(input, events);
  else
    updatePlain(input, events);
  return events;
}

void GestureMode::updatePlain(const FrameInput& input, EventList& events) {
  const double tS = input.tS;
  // A cross missing for at most lostTimeoutS (tracking noise) does not restart the hold.
  const bool formed = crossFormed(input);
  if (!formed && crossSince_ && !crossBrokenSince_) crossBrokenSince_ = tS;
  if (crossBrokenSince_ && tS - *crossBrokenSince_ > config_.lostTimeoutS + kTimeEpsilonS) {
    crossSince_.reset();
    crossBrokenSince_.reset();
  }
  if (!formed) return;
  crossBrokenSince_.reset();
  if (!crossSince_) crossSince_ = tS;
  const double held = tS - *crossSince_;
  if (held < config_.gesture.crossHoldS - kTimeEpsilonS) return;
  Event e{tS, "gesture", nlohmann::ordered_json::object()};
  e.fields["name"] = "cross";
  e.fields["held_s"] = std::round(held * 1000.0) / 1000.0;
  events.push_back(std::move(e));
  augmented_ = true;
  crossSince_.reset();
  dwell_ = SectorDwell(sectorDwellParams(config_));
}

void GestureMode::updateAugmented(const FrameInput& input, EventList& events) {
  const double tS = input.tS;
  const SectorLayout lay = layout();
  const SectorDwell::Step step = dwell_.update(tS, pointerTip(input, config_), fov_, lay);
  if (!step.tipSeen || !dwell_.dwellReached(tS, config_.gesture.regionDwellS)) return;
  const std::size_t region = *dwell_.sector();
  const MenuItem& item = config_.gesture.regions.items[region];
  Event e{tS, "region_selected", nlohmann::ordered_json::object()};
  e.fields["item"] = item.label;
  events.push_back(std::move(e));
  statusDeg_ = lay.centreDeg(region);
  dwell_.disarm();
  if (cursor_.apply(item, tS, events) == ScanCursor::Effect::Leave) augmented_ = false;
}

MenuDraw GestureMode::draw() const {
  MenuDraw d;
  d.centre = fov_.centre;
  if (!augmented_) {
    if (crossSince_) {
      const double frac = std::clamp((lastS_ - *crossSince_) / config_.gesture.crossHoldS, 0.0, 1.0);
      constexpr double kTopDeg = -90;  // the hold arc grows clockwise from 12 o'clock
      if (frac > 0)
        d.progress =
            ArcDraw{config_.gesture.crossNearCentreFrac * fov_.radius, kTopDeg, kTopDeg + 360.0 * frac};
    }
    return d;
  }
  const SectorLayout lay = layout();
  const double innerR = lay.innerR();
  const double midR = (innerR + fov_.radius) / 2;
  for (std::size_t i = 0; i < lay.count(); ++i) {
    const MenuItem& item = config_.gesture.regions.items[i];
    d.sectors.push_back(
        SectorDraw{innerR, fov_.radius, lay.startDeg(i), lay.endDeg(i), item.colour, dwell_.sector() == i});
    d.labels.push_back(LabelDraw{item.label, lay.pointAt(fov_, i, midR)});
  }
  if (dwell_.sector() && dwell_.armed()) {
    const double frac = std::clamp(dwell_.dwellS(lastS_) / config_.gesture.regionDwellS, 0.0, 1.0);
    const std::size_t i = *dwell_.sector();
    if (frac > 0) d.progress = ArcDraw{innerR, lay.startDeg(i), lay.startDeg(i) + frac * lay.widthDeg()};
  }
  if (!cursor_.statusText().empty() && lastS_ - cursor_.statusSetAtS() < config_.statusShowS) {
    const double r = (config_.gesture.centralDiscFrac + config_.statusInsetFrac) * fov_.radius;
    d.status = LabelDraw{cursor_.statusText(), pointAtDeg(fov_, statusDeg_, r)};
  }
  return d;
}

}  // namespace ts::interaction
