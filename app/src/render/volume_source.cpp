#include "app/render/volume_source.hpp"

#include <algorithm>
#include <filesystem>

#include "scans/phantom.hpp"

namespace ts::render {

gfx::VolumeData toVolumeData(const scans::SeriesVolume& volume) {
  const scans::Volume16 v16 = scans::toUint16(volume);
  gfx::VolumeData d;
  d.nx = static_cast<int>(volume.columns);
  d.ny = static_cast<int>(volume.rows);
  d.nz = static_cast<int>(volume.slices);
  d.voxels = v16.voxels;
  d.valueScale = static_cast<float>(v16.slope);
  d.valueOffset = static_cast<float>(v16.intercept);
  return d;
}

gfx::TransferFunction toTransferFunction(const scans::TransferTable& table) {
  gfx::TransferFunction t;
  t.entries.reserve(table.entries.size());
  for (const auto& e : table.entries) t.entries.emplace_back(e[0], e[1], e[2], e[3]);
  return t;
}

gfx::ValueWindow toValueWindow(const scans::ValueRange& range) {
  return {static_cast<float>(range.low), static_cast<float>(range.high)};
}

glm::dvec3 physicalExtent(const scans::SeriesVolume& volume) {
  return {volume.columns * volume.spacing[0], volume.rows * volume.spacing[1],
          volume.slices * volume.spacing[2]};
}

Result<scans::SeriesVolume> loadVolumeSource(const std::string& source) {
  if (source == "phantom:ct") return scans::phantom::ctVolume();
  if (source == "phantom:mr") return scans::phantom::mrVolume();
  std::error_code ec;
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_directory(source, ec)) {
    for (const auto& e : std::filesystem::directory_iterator(source, ec)) {
      if (e.is_regular_file()) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
  } else {
    files.push_back(source);
  }
  if (files.empty()) return makeError(source + ": no files");
  return scans::loadSeriesVolume(files);
}

}  // namespace ts::render
