#pragma once
// Transfer functions for direct volume rendering: colour and opacity as a
// table over a window of volume values (VolumeData's value units). The engine
// knows no modality: the app or scans/ supply the tables and windows.
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace ts::gfx {

// A range of volume values: `low` maps to 0, `high` to 1; values beyond are clamped.
struct ValueWindow {
  float low = 0.0f;
  float high = 1.0f;
};

// Straight (not premultiplied) RGB and opacity, each 0..1, at evenly spaced
// places in a window: entry 0 at its low end, the last at its high end, the end
// entries beyond it. In between, colour is linear and opacity a is linear in
// optical depth -log2(1 - a): between neighbours Δa apart, at most about
// Δa²/(8(1 - a)) more opaque than linear in a (at most 6e-5 in the scans presets), while
// a ramp towards an opaque entry (a = 1) turns opaque early. Opacity is per 1/128
// of the box diagonal; the march corrects it for its step.
struct TransferFunction {
  static constexpr std::size_t kMinEntries = 2;
  static constexpr std::size_t kMaxEntries = 4096;  // Vulkan's least maxImageDimension1D
  std::vector<glm::vec4> entries;
};

using TransferHandle = std::uint32_t;

}  // namespace ts::gfx
