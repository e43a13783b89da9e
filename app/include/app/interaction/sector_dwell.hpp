#pragma once
// Which sector of a SectorLayout the pointer's tip is in, frame by frame, and
// since when (docs/MENUS.md). Shared by the ring menu and the gesture
// regions. Contract:
//  - The tip is located with the layout's hysteresis about the current sector.
//  - A frame without the tip (tool missing or not trusted) keeps the sector.
//    The tool is lost from the first such frame; on the first frame more than
//    lostTimeoutS after that one (seen or not) the sector is left and its
//    dwell restarts on the next entry. At 30 fps, three frames without the
//    tip keep the dwell, four restart it.
//  - The dwell of a sector counts from the stamp of the first frame the tip
//    was located in it; dwellReached() is true on the first frame with the
//    tip seen and tS − tEnter ≥ dwell − kTimeEpsilonS.
//  - disarm(): after an activation the same sector does not dwell again until
//    the tip leaves it (to another sector, out of the annulus, or lost).
#include <Eigen/Core>
#include <cstddef>
#include <optional>

#include "app/interaction/frame_input.hpp"
#include "app/interaction/ring_layout.hpp"

namespace ts::interaction {

struct SectorDwellParams {
  double hysteresisDeg = 2;
  double hysteresisPx = 2;
  double lostTimeoutS = 0.1;
};

class SectorDwell {
 public:
  explicit SectorDwell(SectorDwellParams params) : params_(params) {}

  struct Step {
    bool tipSeen = false;                // the tip was located on this frame
    std::optional<std::size_t> entered;  // the sector the tip entered on this frame
  };

  // One frame: the tip in px, or nullopt when the pointer is not seen.
  Step update(double tS, const std::optional<Eigen::Vector2d>& tipPx, const FovCircle& fov,
              const SectorLayout& layout);

  [[nodiscard]] std::optional<std::size_t> sector() const { return current_; }
  [[nodiscard]] bool armed() const { return armed_; }
  // Seconds since the tip entered the current sector (0 without one or disarmed).
  [[nodiscard]] double dwellS(double tS) const;
  [[nodiscard]] bool dwellReached(double tS, double dwell) const {
    return current_ && armed_ && dwellS(tS) >= dwell - kTimeEpsilonS;
  }

  void disarm();
  // Forget the sector (the layout changed): the tip is located afresh on the
  // next frame and that sector, if any, starts disarmed.
  void resetDisarmed();

 private:
  void leave();

  SectorDwellParams params_;
  std::optional<std::size_t> current_;
  double tEnter_ = 0;
  std::optional<double> lostSince_;  // stamp of the first frame without the tip
  bool armed_ = true;
  bool disarmPending_ = false;  // resetDisarmed(): disarm whatever sector comes next
};

}  // namespace ts::interaction
