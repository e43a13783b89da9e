#pragma once
// How the menus reach the pre-operative scans without knowing ScanView or the
// scan readers (docs/MENUS.md). The viewer implements ScanNavigator over its
// scan view; tests implement it with a fake. The menus call it on the frame
// an item is activated and report the outcome as events and a status label.
#include <cstddef>
#include <optional>
#include <string>

#include "app/interaction/event.hpp"
#include "app/interaction/menu_config.hpp"
#include "core/result.hpp"

namespace ts::interaction {

class ScanNavigator {
 public:
  virtual ~ScanNavigator() = default;
  // How many entries the category has: images of an X-ray study, series of a
  // CT or MR study. 0: the category has none.
  [[nodiscard]] virtual std::size_t count(const std::string& category) const = 0;
  // Shows entry `index` (0 = the newest, then older ones) of the category on
  // the scan view. Ok: its description (series description, image name);
  // error: why it cannot be read ("scans/ct/IMG0007: Pixel Data is 8130 bytes, ...").
  virtual Result<std::string> open(const std::string& category, std::size_t index) = 0;
  // Closes whatever the scan view shows (no-op when nothing is open).
  virtual void close() = 0;
};

// The open category and entry, on top of a ScanNavigator: the steps the menu
// items take, each appending its events (scan_opened, scan_step, scan_none,
// scan_unavailable, scan_closed) and setting the status text.
class ScanCursor {
 public:
  explicit ScanCursor(ScanNavigator& navigator) : navigator_(navigator) {}

  enum class Outcome { Opened, None, Unavailable };

  // Opens the category's newest entry. None: the category is empty and nothing
  // changes. Unavailable: the category is now current at entry 0 (so that
  // Next can move past the unreadable entry), the scan view shows nothing.
  Outcome openCategory(const std::string& category, double tS, EventList& events);
  // Moves the current entry by ±1 within [0, count): at either end nothing happens.
  void step(int delta, double tS, EventList& events);
  // Closes the open scan (scan_closed only if one was open).
  void close(double tS, EventList& events);

  // What an activated item means for the menu that holds it.
  enum class Effect {
    Stay,           // the same menu stays (a step, or a category with none)
    EnterCategory,  // a category with scans was opened: the ring shows its submenu
    Leave,          // Exit (scan closed) or Back: the main ring / the plain view
  };
  // Carries out the item's scan part: open, step, close (Back touches no scan).
  Effect apply(const MenuItem& item, double tS, EventList& events);

  [[nodiscard]] const std::optional<std::string>& category() const { return category_; }
  [[nodiscard]] std::size_t index() const { return index_; }
  // "CT: none", "CT: unavailable" from the last outcome, with when it was set.
  [[nodiscard]] const std::string& statusText() const { return status_; }
  [[nodiscard]] double statusSetAtS() const { return statusAt_; }

 private:
  bool openEntry(std::size_t index, bool isStep, double tS, EventList& events);  // false: unavailable

  ScanNavigator& navigator_;
  std::optional<std::string> category_;
  std::size_t index_ = 0;
  bool shown_ = false;  // the scan view shows an entry
  std::string status_;
  double statusAt_ = 0;
};

}  // namespace ts::interaction
