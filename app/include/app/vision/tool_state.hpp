#pragma once
// What the tracker says about one tool in one frame (issue 3 §2, issue 14 §1).
#include <Eigen/Core>
#include <cstdint>
#include <string>

namespace ts::vision {

// Why a state is (or is not) to be believed; a bitmask in ToolState::flags.
enum class TrackFlag : std::uint32_t {
  Occluded = 1u << 0,  // a blob was found but its measurement was refused (hidden, cut, self-contradicting)
  Partial =
      1u << 1,  // the blob is narrower than the shaft the measured pose predicts: part of the strip is hidden
  Glare = 1u << 2,      // near-white glare on the strip: the frame was not measured
  Predicted = 1u << 3,  // no accepted measurement this frame: the position is the filter's prediction
  Restarted = 1u << 4,  // a confident measurement far from the prediction restarted the track here
  Uncertain = 1u << 5,  // measured, but the filtered position's uncertainty exceeds what is trusted
};

constexpr std::uint32_t flagBit(TrackFlag f) { return static_cast<std::uint32_t>(f); }
// The flags under which a state is not trustworthy (Restarted is information, not doubt).
constexpr std::uint32_t kUntrustedFlags = flagBit(TrackFlag::Occluded) | flagBit(TrackFlag::Partial) |
                                          flagBit(TrackFlag::Glare) | flagBit(TrackFlag::Predicted) |
                                          flagBit(TrackFlag::Uncertain);

// "occluded|predicted" (names in the order of the enum), "" for none: track.csv's flags column.
std::string flagNames(std::uint32_t flags);

struct ToolState {
  std::string tool;  // ToolSpec::name
  int toolIndex = -1;
  bool visible = false;         // with hysteresis (TrackerConfig); may coast on the prediction
  bool measured = false;        // an accepted measurement in this frame (else predicted)
  double confidence = 0;        // 0..1: how well the measured pose explains the image; 0 when not measured
  std::uint32_t flags = 0;      // TrackFlag bits
  Eigen::Vector2d pixel{0, 0};  // strip centre in the (distorted) image, px
  double breadthPx = 0;         // marker breadth across the shaft, px
  Eigen::Vector3d positionMm{0, 0, 0};  // strip centre on the axis, camera frame (filtered)
  Eigen::Vector3d velocityMmPerS{0, 0, 0};
  Eigen::Vector3d axis{0, 0, 0};  // unit shaft direction, tip towards the entry (last accepted measurement)
  std::int64_t frameIndex = 0;
  double captureTimeMs = 0;

  [[nodiscard]] bool has(TrackFlag f) const { return (flags & flagBit(f)) != 0; }
  // Overlays, grabs and dwells run only on a trusted state: visible, measured in this frame, no doubt flag.
  [[nodiscard]] bool trusted() const { return visible && measured && (flags & kUntrustedFlags) == 0; }
};

}  // namespace ts::vision
