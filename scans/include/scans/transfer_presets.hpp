#pragma once
// Transfer-function presets for direct volume rendering of CT and MR, as data
// (no Vulkan): a table of colour and opacity evenly spaced over a window of
// values. CT windows are fixed in Hounsfield units; MR has no absolute units,
// so its table spans the display window. The app uploads the table once and
// passes the window with each draw.
#include <array>
#include <optional>
#include <vector>

#include "scans/scan_image.hpp"

namespace ts::scans {

enum class TransferPreset { CtBone, CtSoftTissue, Mr };

// A range of values: the table's entry 0 lies at `low`, its last entry at `high`.
struct ValueRange {
  double low = 0.0;
  double high = 1.0;
};

struct TransferTable {
  static constexpr int kEntries = 256;
  // Straight (not premultiplied) RGB and opacity, each 0..1; opacity per 1/128 of the
  // volume box's diagonal. Linear between entries, the end entries beyond the window.
  std::vector<std::array<float, 4>> entries;
  // The window in the modality's units (CT: Hounsfield units); none: the display window (MR).
  std::optional<ValueRange> window;
};

// CT bone: opaque from 180 HU (full at 700 HU), yellowish to white towards 1200 HU.
// CT soft tissue: faint tissue from 20 to 130 HU, contrast vessels from 150 to 600 HU.
// MR: faint from a quarter of the display window, full from 60 % of it.
TransferTable transferPreset(TransferPreset preset);

// The values a display window spans: [centre - width/2, centre + width/2].
ValueRange valueRange(const Window& display);
// The window `table` spans: its own, or the display window's.
ValueRange transferWindow(const TransferTable& table, const Window& display);

}  // namespace ts::scans
