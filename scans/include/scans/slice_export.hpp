#pragma once
// One windowed 8-bit slice of a DICOM file, series folder or patient folder:
// what `toolsight scan export` writes (the CLI only parses flags and encodes).
#include <cstddef>
#include <filesystem>
#include <optional>

#include "core/result.hpp"
#include "scans/display.hpp"

namespace ts::scans {

// A folder, or a DICOMDIR file (any case): read as a catalogue, not as one image.
bool isScanFolder(const std::filesystem::path& path);

struct SliceRequest {
  // Slice index: in a volume of single-frame slices, in increasing position
  // along the normal; in a series of images, in instance order; in one file,
  // its frame.
  std::size_t slice = 0;
  // Frame of a multi-frame image (a series of images, or one file). Refused on
  // a volume of single-frame slices; in one file it must agree with `slice`
  // when both are given.
  std::optional<std::size_t> frame;
  // Which series of a folder holding several (0 = newest); required then.
  std::optional<std::size_t> series;
  // Unset: the file's window, else the values' min..max.
  std::optional<Window> window;
};

// The slice `request` names, rendered for display (renderFrame / renderGrey).
// Errors name the path or the option (`--frame`, `--series`) and the range.
Result<Image8> exportSlice(const std::filesystem::path& path, const SliceRequest& request);

}  // namespace ts::scans
