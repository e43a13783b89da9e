// The presets' colour and opacity ramps (smoothstep between the named values),
// sampled at TransferTable::kEntries evenly spaced values of their window.
#include "scans/transfer_presets.hpp"

#include <algorithm>
#include <cstddef>

namespace ts::scans {
namespace {

using Rgb = std::array<double, 3>;

double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

Rgb mix(const Rgb& a, const Rgb& b, double t) {
  return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
}

struct Sample {
  Rgb color{};
  double opacity = 0.0;
};

// CT bone, at v HU.
struct CtBone {
  static constexpr ValueRange kWindow{180.0, 1200.0};
  static constexpr double kOpacity = 0.35;
  static constexpr Rgb kDense{0.85, 0.75, 0.6}, kCortical{1.0, 0.98, 0.92};
  Sample operator()(double v) const {
    return {mix(kDense, kCortical, smoothstep(500.0, 1200.0, v)), kOpacity * smoothstep(180.0, 700.0, v)};
  }
};

// CT soft tissue and contrast-filled vessels, at v HU; transparent between them.
struct CtSoftTissue {
  static constexpr ValueRange kWindow{20.0, 600.0};
  static constexpr double kTissueOpacity = 0.04, kVesselOpacity = 0.4;
  static constexpr Rgb kTissue{0.8, 0.35, 0.3}, kVessel{1.0, 0.15, 0.1};
  Sample operator()(double v) const {
    const double tissue = smoothstep(20.0, 60.0, v) * (1.0 - smoothstep(90.0, 130.0, v));
    const double vessel = smoothstep(150.0, 220.0, v) * (1.0 - smoothstep(450.0, 600.0, v));
    const double sum = tissue + vessel;
    if (sum <= 0.0) return {};
    return {mix(kTissue, kVessel, vessel / sum), tissue * kTissueOpacity + vessel * kVesselOpacity};
  }
};

// MR at n, the place in the display window (0 at its low end, 1 at its high end).
struct Mr {
  static constexpr double kOpacity = 0.12;
  static constexpr Rgb kColor{0.9, 0.85, 0.8};
  Sample operator()(double n) const { return {kColor, kOpacity * smoothstep(0.25, 0.6, n)}; }
};

// Samples `ramp` over [low, high]. A transparent entry takes the colour of the nearest
// visible one, so that interpolating towards it fades opacity without darkening colour.
template <typename Ramp>
std::vector<std::array<float, 4>> sampleRamp(const Ramp& ramp, ValueRange over) {
  const int n = TransferTable::kEntries;
  std::vector<Sample> s(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    s[static_cast<std::size_t>(i)] = ramp(over.low + (over.high - over.low) * i / (n - 1));
  for (int i = 0; i < n; ++i) {
    if (s[static_cast<std::size_t>(i)].opacity > 0.0) continue;
    for (int d = 1; d < n; ++d) {
      const int lo = i - d, hi = i + d;
      if (lo >= 0 && s[static_cast<std::size_t>(lo)].opacity > 0.0) {
        s[static_cast<std::size_t>(i)].color = s[static_cast<std::size_t>(lo)].color;
        break;
      }
      if (hi < n && s[static_cast<std::size_t>(hi)].opacity > 0.0) {
        s[static_cast<std::size_t>(i)].color = s[static_cast<std::size_t>(hi)].color;
        break;
      }
    }
  }
  std::vector<std::array<float, 4>> entries;
  entries.reserve(s.size());
  for (const Sample& e : s)
    entries.push_back({static_cast<float>(e.color[0]), static_cast<float>(e.color[1]),
                       static_cast<float>(e.color[2]), static_cast<float>(e.opacity)});
  return entries;
}

}  // namespace

TransferTable transferPreset(TransferPreset preset) {
  switch (preset) {
    case TransferPreset::CtBone:
      return {sampleRamp(CtBone{}, CtBone::kWindow), CtBone::kWindow};
    case TransferPreset::CtSoftTissue:
      return {sampleRamp(CtSoftTissue{}, CtSoftTissue::kWindow), CtSoftTissue::kWindow};
    case TransferPreset::Mr:
      break;
  }
  return {sampleRamp(Mr{}, ValueRange{0.0, 1.0}), std::nullopt};
}

ValueRange valueRange(const Window& display) {
  return {display.centre - 0.5 * display.width, display.centre + 0.5 * display.width};
}

ValueRange transferWindow(const TransferTable& table, const Window& display) {
  return table.window ? *table.window : valueRange(display);
}

}  // namespace ts::scans
