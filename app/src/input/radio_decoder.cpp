#include "app/input/radio_decoder.hpp"

namespace ts::input {

namespace {

constexpr int kButton1Bit = 1;
constexpr int kButton2Bit = 2;

SwitchChange change(SwitchChange::Kind kind, double tMs, int value) {
  return {tMs, kind, (value & kButton1Bit) != 0, (value & kButton2Bit) != 0};
}

}  // namespace

RadioDecoder::RadioDecoder(RadioParams params, double startMs) : params_(params), lastValidMs_(startMs) {}

std::optional<int> RadioDecoder::decodeByte(std::uint8_t byte) {
  if (byte < '0' || byte > '3') return std::nullopt;
  return byte - '0';  // appendix B: the digit's bits are the two buttons
}

void RadioDecoder::feed(std::span<const std::uint8_t> bytes, double tMs, SwitchChanges& out) {
  tick(tMs, out);
  for (const std::uint8_t b : bytes) {
    const std::optional<int> value = decodeByte(b);
    if (!value) {
      ++garbage_;  // ignored: neither a press nor a sign of life
      continue;
    }
    acceptValue(*value, tMs, out);
  }
}

void RadioDecoder::acceptValue(int value, double tMs, SwitchChanges& out) {
  ++valid_;
  lastValidMs_ = tMs;
  if (value == candidate_) {
    ++runLength_;
  } else {
    candidate_ = value;
    runLength_ = 1;
  }
  if (runLength_ < params_.debounceBytes) return;
  if (!linkOk_) {
    // A confirmed value after a loss: the link is back, from released.
    linkOk_ = true;
    out.push_back(change(SwitchChange::Kind::LinkRestored, tMs, stable_));
  }
  if (value != stable_) {
    stable_ = value;
    out.push_back(change(SwitchChange::Kind::Buttons, tMs, stable_));
  }
}

void RadioDecoder::tick(double nowMs, SwitchChanges& out) {
  if (!linkOk_) return;
  const double lostAtMs = lastValidMs_ + params_.linkTimeoutMs;
  if (nowMs < lostAtMs) return;
  if (stable_ != 0) {
    stable_ = 0;
    out.push_back(change(SwitchChange::Kind::Buttons, lostAtMs, stable_));
  }
  linkOk_ = false;
  candidate_ = -1;
  runLength_ = 0;
  out.push_back(change(SwitchChange::Kind::LinkLost, lostAtMs, stable_));
}

interaction::SwitchState RadioDecoder::state() const {
  return {(stable_ & kButton1Bit) != 0, (stable_ & kButton2Bit) != 0, linkOk_};
}

}  // namespace ts::input
