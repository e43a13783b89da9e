#include "scans/display.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace ts::scans {

std::uint8_t applyWindow(double x, const Window& w) {
  const double width = std::max(1.0, w.width);
  const double lo = w.centre - 0.5 - (width - 1.0) / 2.0;
  const double hi = w.centre - 0.5 + (width - 1.0) / 2.0;
  if (x <= lo) return 0;
  if (x > hi) return 255;
  if (width <= 1.0) return 255;
  const double y = ((x - (w.centre - 0.5)) / (width - 1.0) + 0.5) * 255.0;
  return static_cast<std::uint8_t>(std::clamp(std::lround(y), 0L, 255L));
}

Result<Window> parseWindow(const std::string& text) {
  const auto bad = [&] {
    return makeError("expected CENTRE,WIDTH, two finite numbers with WIDTH >= 1 (got " + text + ")");
  };
  const auto comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) return bad();
  double v[2] = {0, 0};
  const std::string part[2] = {text.substr(0, comma), text.substr(comma + 1)};
  for (int i = 0; i < 2; ++i) {
    char* end = nullptr;
    v[i] = std::strtod(part[i].c_str(), &end);
    if (part[i].empty() || end != part[i].c_str() + part[i].size() || !std::isfinite(v[i])) return bad();
  }
  if (v[1] < 1.0) return bad();
  return Window{v[0], v[1]};
}

Image8 renderGrey(const float* values, unsigned width, unsigned height, const Window& window, bool invert,
                  const std::uint8_t* padding) {
  Image8 out;
  out.width = width;
  out.height = height;
  out.channels = 1;
  const std::size_t n = static_cast<std::size_t>(width) * height;
  out.pixels.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (padding != nullptr && padding[i] != 0) {
      out.pixels[i] = 0;
      continue;
    }
    const std::uint8_t v = applyWindow(values[i], window);
    out.pixels[i] = invert ? static_cast<std::uint8_t>(255 - v) : v;
  }
  return out;
}

Result<Image8> renderFrame(const ScanImage& image, unsigned frame, const std::optional<Window>& window) {
  const ScanHeader& h = image.header;
  if (frame >= h.frames)
    return makeError(h.path.string() + ": frame " + std::to_string(frame) + " out of range (the image has " +
                     std::to_string(h.frames) + " frame" + (h.frames == 1 ? "" : "s") + ")");
  const std::size_t perFrame = image.pixelsPerFrame();
  const float* base = image.values.data() + static_cast<std::size_t>(frame) * perFrame * image.samples;
  if (image.samples == 1) {
    const std::uint8_t* pad = image.padding.empty() ? nullptr : image.padding.data() + frame * perFrame;
    if (!window && !h.window && h.voiLut && !h.voiLut->data.empty()) {
      // VOI LUT: value -> LUT entry -> 0..255.
      const VoiLut& lut = *h.voiLut;
      const double outMax = std::ldexp(1.0, static_cast<int>(lut.bits)) - 1.0;
      Image8 out{h.columns, h.rows, 1, std::vector<std::uint8_t>(perFrame)};
      for (std::size_t i = 0; i < perFrame; ++i) {
        if (pad != nullptr && pad[i] != 0) continue;
        const double k =
            std::clamp(std::floor(base[i] - lut.firstMapped), 0.0, static_cast<double>(lut.data.size() - 1));
        const auto y =
            static_cast<std::uint8_t>(std::lround(lut.data[static_cast<std::size_t>(k)] / outMax * 255.0));
        out.pixels[i] = h.invertedForDisplay() ? static_cast<std::uint8_t>(255 - y) : y;
      }
      return out;
    }
    return renderGrey(base, h.columns, h.rows, window.value_or(defaultWindow(image)), h.invertedForDisplay(),
                      pad);
  }
  Image8 out{h.columns, h.rows, 3, std::vector<std::uint8_t>(perFrame * 3)};
  const unsigned bits = std::min(16u, std::max(8u, image.sampleBits));
  const double scale = 255.0 / (std::ldexp(1.0, static_cast<int>(bits)) - 1.0);
  for (std::size_t i = 0; i < perFrame * 3; ++i) {
    out.pixels[i] = window ? applyWindow(base[i], *window)
                           : static_cast<std::uint8_t>(std::clamp(std::lround(base[i] * scale), 0L, 255L));
  }
  return out;
}

}  // namespace ts::scans
