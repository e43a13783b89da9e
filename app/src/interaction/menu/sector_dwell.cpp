#include "app/interaction/sector_dwell.hpp"

namespace ts::interaction {

SectorDwell::Step SectorDwell::update(double tS, const std::optional<Eigen::Vector2d>& tipPx,
                                      const FovCircle& fov, const SectorLayout& layout) {
  Step step;
  if (!tipPx && !lostSince_) lostSince_ = tS;
  if (lostSince_ && tS - *lostSince_ > params_.lostTimeoutS + kTimeEpsilonS) leave();
  if (!tipPx) return step;
  lostSince_.reset();
  step.tipSeen = true;
  const std::optional<std::size_t> next =
      layout.locate(toPolar(fov, *tipPx), current_, params_.hysteresisDeg, params_.hysteresisPx);
  if (next != current_) {
    current_ = next;
    tEnter_ = tS;
    armed_ = true;
    step.entered = next;
  }
  if (disarmPending_) {
    disarmPending_ = false;
    armed_ = !next.has_value();
  }
  return step;
}

double SectorDwell::dwellS(double tS) const { return current_ && armed_ ? tS - tEnter_ : 0.0; }

void SectorDwell::disarm() { armed_ = false; }

void SectorDwell::resetDisarmed() {
  current_.reset();
  armed_ = false;
  disarmPending_ = true;
}

void SectorDwell::leave() {
  current_.reset();
  armed_ = true;
  disarmPending_ = false;
}

}  // namespace ts::interaction
