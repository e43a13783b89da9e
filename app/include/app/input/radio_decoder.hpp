#pragma once
// Decodes the byte stream of the thesis's radio switch (§3.4.1, appendix B):
// the module on the tool sends one ASCII byte about 60 times a second, '0'
// none pressed, '1' button 1, '2' button 2, '3' both. Pure logic: bytes and
// their arrival time in, debounced changes out; the caller's clock drives the
// link-loss timeout through tick(), so tests run on fake time.
#include <cstdint>
#include <optional>
#include <span>

#include "app/input/switch_source.hpp"

namespace ts::input {

struct RadioParams {
  // A new button value becomes the state once this many consecutive valid
  // bytes carry it (2 bytes = 33 ms at 60 Hz): a single corrupted byte that
  // still decodes changes nothing.
  int debounceBytes = 2;
  // No valid byte for this long: the link is lost and both buttons read
  // released, so a dropout while pressed cannot leave a button stuck. 15
  // byte periods at 60 Hz.
  double linkTimeoutMs = 250;
};

class RadioDecoder {
 public:
  // startMs: the link timeout runs from here until the first valid byte.
  explicit RadioDecoder(RadioParams params = {}, double startMs = 0);

  // Bytes that arrived at tMs (non-decreasing across calls). Checks the
  // timeout first, so a gap before them is reported as lost, then restored.
  // Appends the changes to out.
  void feed(std::span<const std::uint8_t> bytes, double tMs, SwitchChanges& out);
  // Declares the link lost at (last valid byte + linkTimeoutMs) once nowMs is
  // past it; before that a release (when pressed) so consumers of Buttons
  // changes alone also see the buttons up.
  void tick(double nowMs, SwitchChanges& out);

  [[nodiscard]] interaction::SwitchState state() const;
  [[nodiscard]] std::uint64_t garbageBytes() const { return garbage_; }  // bytes other than '0'..'3'
  [[nodiscard]] std::uint64_t validBytes() const { return valid_; }
  [[nodiscard]] const RadioParams& params() const { return params_; }

  // The button value a byte encodes ('0'..'3' -> 0..3), or none for garbage.
  [[nodiscard]] static std::optional<int> decodeByte(std::uint8_t byte);

 private:
  void acceptValue(int value, double tMs, SwitchChanges& out);

  RadioParams params_;
  int stable_ = 0;      // debounced value: bit 0 button 1, bit 1 button 2
  int candidate_ = -1;  // value of the current run of identical valid bytes; -1 none
  int runLength_ = 0;
  bool linkOk_ = true;
  double lastValidMs_ = 0;
  std::uint64_t garbage_ = 0;
  std::uint64_t valid_ = 0;
};

}  // namespace ts::input
