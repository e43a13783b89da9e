// A folder of DICOM slices (docs/SCANS.md) as `scan` and the viewer read it:
// catalogued (scanFolder), then each series read into one volume
// (loadSeriesVolume). The input holds up to kMaxSlices files, split at
// kSliceSeparator (the rest after the last split is the last file), so a seed
// is slices of one series joined by the separator and the fuzzer mutates their
// headers against each other (positions, orientations, sizes, series).
#include <algorithm>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_support.hpp"
#include "scans/catalogue.hpp"
#include "scans/series_volume.hpp"

namespace {

constexpr std::string_view kSliceSeparator = "--ts-next-slice--";
// A series reader's cases (order, gaps, duplicates, mixed sizes) show with three.
constexpr std::size_t kMaxSlices = 3;

std::vector<std::string_view> splitSlices(std::string_view input) {
  std::vector<std::string_view> slices;
  while (slices.size() + 1 < kMaxSlices) {
    const std::size_t at = input.find(kSliceSeparator);
    if (at == std::string_view::npos) break;
    slices.push_back(input.substr(0, at));
    input.remove_prefix(at + kSliceSeparator.size());
  }
  slices.push_back(input);
  return slices;
}

// Invariants of a volume that loaded: sizes agree with the voxel buffers.
void checkVolume(const ts::scans::SeriesVolume& v) {
  ts::fuzz::require(v.columns > 0 && v.rows > 0 && v.slices > 0);
  ts::fuzz::require(v.voxels.size() == v.voxelCount());
  ts::fuzz::require(v.padding.empty() || v.padding.size() == v.voxelCount());
  ts::fuzz::require(v.files.size() <= v.slices && v.sopInstanceUids.size() <= v.slices);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  const fs::path folder = ts::fuzz::scratchDir() / "series";
  std::error_code ec;
  fs::remove_all(folder, ec);
  fs::create_directories(folder);
  const auto slices = splitSlices(ts::fuzz::asText(data, size));
  for (std::size_t i = 0; i < slices.size(); ++i)
    ts::fuzz::writeScratchFile(reinterpret_cast<const std::uint8_t*>(slices[i].data()), slices[i].size(),
                               "series/slice" + std::to_string(i) + ".dcm");

  const auto catalogue = ts::scans::scanFolder(folder);
  if (!catalogue) {
    ts::fuzz::requireOneLine(catalogue.error());
    return 0;
  }
  std::size_t catalogued = catalogue->errors.size();
  for (const auto& error : catalogue->errors)
    ts::fuzz::require(!error.reason.empty() && error.reason.find('\n') == std::string::npos);
  for (const auto* series : catalogue->allSeries()) {
    catalogued += series->files.size();
    const auto volume = ts::scans::loadSeriesVolume(series->files);
    if (volume)
      checkVolume(*volume);
    else
      ts::fuzz::requireOneLine(volume.error());
  }
  // Every file is either in a series or in the errors, never lost.
  ts::fuzz::require(catalogued == slices.size());
  return 0;
}
