#include "scans/slice_export.hpp"

#include <algorithm>
#include <cctype>
#include <string>
#include <system_error>
#include <utility>

#include "scans/catalogue.hpp"
#include "scans/scan_image.hpp"
#include "scans/series_images.hpp"
#include "scans/series_volume.hpp"

namespace ts::scans {

namespace fs = std::filesystem;

bool isScanFolder(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return true;
  std::string n = path.filename().string();
  std::transform(n.begin(), n.end(), n.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return n == "DICOMDIR";
}

namespace {

Result<Image8> sliceOfFile(const fs::path& path, const SliceRequest& request) {
  auto image = readScanImage(path);
  if (!image) return makeError(image.message());
  // One file: its frames are its slices.
  if (request.frame && request.slice > 0 && request.slice != *request.frame)
    return makeError("--frame: a single file's frames are its slices; give --slice or --frame, not both");
  const std::size_t frame = request.frame ? *request.frame : request.slice;
  return renderFrame(*image, static_cast<unsigned>(frame), request.window);
}

Result<Image8> sliceOfVolume(const fs::path& path, SeriesVolume volume, const SliceRequest& request) {
  if (request.slice >= volume.slices)
    return makeError(path.string() + ": slice " + std::to_string(request.slice) +
                     " out of range (the series has " + std::to_string(volume.slices) + " slices)");
  const std::size_t perSlice = static_cast<std::size_t>(volume.columns) * volume.rows;
  Window window{};
  if (request.window) {
    window = *request.window;
  } else if (volume.window) {
    window = *volume.window;
  } else {
    const ValueStats s = computeStats(volume);
    window = Window{(s.min + s.max) / 2.0, std::max(1.0, s.max - s.min + 1.0)};
  }
  const std::uint8_t* padding =
      volume.padding.empty() ? nullptr : volume.padding.data() + perSlice * request.slice;
  return renderGrey(volume.voxels.data() + perSlice * request.slice, volume.columns, volume.rows, window,
                    volume.invertedForDisplay, padding);
}

}  // namespace

Result<Image8> exportSlice(const fs::path& path, const SliceRequest& request) {
  if (!isScanFolder(path)) return sliceOfFile(path, request);
  auto catalogue = scanFolder(path);
  if (!catalogue) return makeError(catalogue.message());
  const auto all = catalogue->allSeries();
  if (all.empty()) {
    if (!catalogue->errors.empty())
      return makeError(catalogue->errors.front().file.string() + ": " + catalogue->errors.front().reason);
    return makeError(path.string() + ": no DICOM images found");
  }
  if (request.series && *request.series >= all.size())
    return makeError(path.string() + ": --series " + std::to_string(*request.series) +
                     " out of range (the folder holds " + std::to_string(all.size()) + " series)");
  if (all.size() > 1 && !request.series)
    return makeError(path.string() + ": holds " + std::to_string(all.size()) +
                     " series; give the folder of one series or --series N (0 = newest)");
  SeriesImages series = readSeriesImages(*all[request.series.value_or(0)]);
  if (!series.errors.empty())
    return makeError(series.errors.front().file.string() + ": " + series.errors.front().reason);
  if (formsSliceVolume(series.images)) {
    if (request.frame)
      return makeError("--frame: " + path.string() +
                       " is a volume of single-frame slices; choose one with --slice");
    auto volume = buildSeriesVolume(std::move(series.images));
    if (!volume) return makeError(volume.message());
    return sliceOfVolume(path, std::move(*volume), request);
  }
  sortByInstance(series.images);
  if (request.slice >= series.images.size())
    return makeError(path.string() + ": image " + std::to_string(request.slice) +
                     " out of range (the series has " + std::to_string(series.images.size()) + " images)");
  return renderFrame(series.images[request.slice], static_cast<unsigned>(request.frame.value_or(0)),
                     request.window);
}

}  // namespace ts::scans
