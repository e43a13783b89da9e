#pragma once
// Windowed 8-bit rendering of one frame / slice for display and export.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "scans/scan_image.hpp"

namespace ts::scans {

// An 8-bit image, row-major, `channels` interleaved (1 grey, 3 RGB).
struct Image8 {
  unsigned width = 0;
  unsigned height = 0;
  unsigned channels = 1;
  std::vector<std::uint8_t> pixels;
};

// DICOM linear VOI function (PS3.3 C.11.2.1.2.1) to 0..255.
std::uint8_t applyWindow(double value, const Window& window);

// A window given as text, "CENTRE,WIDTH" in modality units (e.g. "40,400"):
// exactly two finite numbers, the width >= 1. The error is the reason alone
// (the caller names the flag or field).
Result<Window> parseWindow(const std::string& text);

// Renders frame `frame` of `image`. Grey: `window` if given, else the file's
// window, else its VOI LUT, else min..max; MONOCHROME1 is inverted so that
// display is always "high = bright"; padding pixels are black. Colour: RGB
// scaled from Bits Stored to 8 bits (a given window applies per channel).
Result<Image8> renderFrame(const ScanImage& image, unsigned frame,
                           const std::optional<Window>& window = std::nullopt);

// Renders a grey slice of modality values (e.g. a volume slice); padding
// mask optional (same size, 1 = padding).
Image8 renderGrey(const float* values, unsigned width, unsigned height, const Window& window, bool invert,
                  const std::uint8_t* padding = nullptr);

}  // namespace ts::scans
