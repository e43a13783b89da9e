#pragma once
// The ring menu of thesis §4.2 (dwell) and §4.3 (handle switch), docs/MENUS.md.
// A band near the border of the field of view, divided into the main ring's
// sectors (MRI, CT, X-Ray, Exit). The pointer's tip in a sector highlights it;
//  - Dwell: the tip kept in the sector for ring.dwellS activates it, on the
//    first frame with tS − tEnter ≥ dwellS (SectorDwell). After an activation
//    the sector under the tip does not activate again until the tip leaves it.
//  - Switch: a press of button 1 (released → pressed, link up) while the tip
//    is in a sector activates it at once; a press within switchDebounceS of
//    the last accepted press is bounce and ignored. A tip unseen for at most
//    lostTimeoutS still counts as in its sector.
// Activating a category opens its newest scan and, if the category has any,
// turns the ring into the submenu (Previous, Next, Back; fig. 4.5). Exit
// closes the open scan. Events: menu_entered, menu_activated, and the
// ScanCursor's scan_* events.
#include <optional>
#include <string>

#include "app/interaction/menu.hpp"
#include "app/interaction/sector_dwell.hpp"

namespace ts::interaction {

class RingMenu final : public Menu {
 public:
  // config.mode must be Dwell or Switch.
  RingMenu(const MenuConfig& config, const FovCircle& fov, ScanNavigator& navigator);

  EventList update(const FrameInput& input) override;
  [[nodiscard]] MenuDraw draw() const override;

  // The main-ring item whose submenu is shown, or nullopt on the main ring.
  [[nodiscard]] std::optional<std::string> submenuOf() const;
  [[nodiscard]] const ScanCursor& cursor() const { return cursor_; }

 private:
  [[nodiscard]] const SectorRing& ring() const;
  [[nodiscard]] SectorLayout layout() const;
  [[nodiscard]] bool switchPressed(const FrameInput& input);
  void activate(std::size_t sector, double tS, EventList& events);

  MenuConfig config_;
  FovCircle fov_;
  ScanCursor cursor_;
  SectorDwell dwell_;
  std::optional<std::size_t> submenuOf_;  // index in config.ring.main
  bool button1Was_ = false;
  std::optional<double> lastAcceptedPressS_;
  double statusDeg_ = 0;  // the status label sits at the activated sector's angle
  double lastS_ = 0;
};

}  // namespace ts::interaction
