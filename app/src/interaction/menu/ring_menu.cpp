#include "app/interaction/ring_menu.hpp"

#include <algorithm>
#include <cassert>

namespace ts::interaction {

RingMenu::RingMenu(const MenuConfig& config, const FovCircle& fov, ScanNavigator& navigator)
    : config_(config), fov_(fov), cursor_(navigator), dwell_(sectorDwellParams(config)) {
  assert(config_.mode == MenuMode::Dwell || config_.mode == MenuMode::Switch);
  assert(!config_.ring.main.items.empty() && !config_.ring.submenu.items.empty());
}

std::optional<std::string> RingMenu::submenuOf() const {
  if (!submenuOf_) return std::nullopt;
  return config_.ring.main.items[*submenuOf_].label;
}

const SectorRing& RingMenu::ring() const { return submenuOf_ ? config_.ring.submenu : config_.ring.main; }

SectorLayout RingMenu::layout() const {
  return SectorLayout(ring().items.size(), ring().firstCentreDeg, config_.ring.bandInnerFrac * fov_.radius,
                      config_.ring.bandOuterFrac * fov_.radius);
}

bool RingMenu::switchPressed(const FrameInput& input) {
  // With the link down the buttons read released; keeping the last state means
  // a button held across a dropout is not a new press when the link returns.
  if (!input.buttons.linkOk) return false;
  const bool edge = input.buttons.button1 && !button1Was_;
  button1Was_ = input.buttons.button1;
  if (!edge) return false;
  if (lastAcceptedPressS_ && input.tS - *lastAcceptedPressS_ < config_.ring.switchDebounceS - kTimeEpsilonS)
    return false;
  lastAcceptedPressS_ = input.tS;
  return true;
}

EventList RingMenu::update(const FrameInput& input) {
  EventList events;
  lastS_ = input.tS;
  const SectorDwell::Step step = dwell_.update(input.tS, pointerTip(input, config_), fov_, layout());
  const bool pressed = switchPressed(input);
  if (step.entered) {
    Event e{input.tS, "menu_entered", nlohmann::ordered_json::object()};
    e.fields["item"] = ring().items[*step.entered].label;
    events.push_back(std::move(e));
  }
  const std::optional<std::size_t> sector = dwell_.sector();
  if (!sector) return events;
  const bool dwelt =
      config_.mode == MenuMode::Dwell && step.tipSeen && dwell_.dwellReached(input.tS, config_.ring.dwellS);
  const bool switched = config_.mode == MenuMode::Switch && pressed;
  if (dwelt || switched) activate(*sector, input.tS, events);
  return events;
}

void RingMenu::activate(std::size_t sector, double tS, EventList& events) {
  const MenuItem item = ring().items[sector];
  std::string path = "main/";
  if (submenuOf_) path += config_.ring.main.items[*submenuOf_].label + "/";
  Event e{tS, "menu_activated", nlohmann::ordered_json::object()};
  e.fields["item"] = item.label;
  e.fields["path"] = path + item.label;
  e.fields["mode"] = std::string(menuModeName(config_.mode));
  events.push_back(std::move(e));
  statusDeg_ = layout().centreDeg(sector);

  const std::optional<std::size_t> ringBefore = submenuOf_;
  switch (cursor_.apply(item, tS, events)) {
    case ScanCursor::Effect::Stay:
      break;
    case ScanCursor::Effect::EnterCategory:
      if (!submenuOf_) submenuOf_ = sector;
      break;
    case ScanCursor::Effect::Leave:
      submenuOf_.reset();
      break;
  }
  if (submenuOf_ != ringBefore)
    dwell_.resetDisarmed();
  else
    dwell_.disarm();
}

MenuDraw RingMenu::draw() const {
  MenuDraw d;
  d.centre = fov_.centre;
  const SectorLayout lay = layout();
  const double midR = (lay.innerR() + lay.outerR()) / 2;
  for (std::size_t i = 0; i < lay.count(); ++i) {
    const MenuItem& item = ring().items[i];
    d.sectors.push_back(SectorDraw{lay.innerR(), lay.outerR(), lay.startDeg(i), lay.endDeg(i), item.colour,
                                   dwell_.sector() == i});
    d.labels.push_back(LabelDraw{item.label, lay.pointAt(fov_, i, midR)});
  }
  if (config_.mode == MenuMode::Dwell && dwell_.sector() && dwell_.armed()) {
    const double frac = std::clamp(dwell_.dwellS(lastS_) / config_.ring.dwellS, 0.0, 1.0);
    const std::size_t i = *dwell_.sector();
    if (frac > 0) d.progress = ArcDraw{midR, lay.startDeg(i), lay.startDeg(i) + frac * lay.widthDeg()};
  }
  if (!cursor_.statusText().empty() && lastS_ - cursor_.statusSetAtS() < config_.statusShowS) {
    const double r = (config_.ring.bandInnerFrac - config_.statusInsetFrac) * fov_.radius;
    d.status = LabelDraw{cursor_.statusText(), pointAtDeg(fov_, statusDeg_, r)};
  }
  return d;
}

}  // namespace ts::interaction
