#include "scans/series_images.hpp"

#include <algorithm>

namespace ts::scans {

SeriesImages readSeriesImages(const CatalogueSeries& series) {
  SeriesImages r;
  for (const auto& f : series.files) {
    auto im = readScanImage(f);
    if (im) {
      r.images.push_back(std::move(im.value()));
    } else {
      r.errors.push_back({f, reasonWithoutFile(im.message(), f)});
    }
  }
  return r;
}

bool formsSliceVolume(const std::vector<ScanImage>& images) {
  return !images.empty() && std::all_of(images.begin(), images.end(), [](const ScanImage& im) {
    return im.header.geometry.hasPosition && im.header.geometry.hasOrientation && im.samples == 1 &&
           im.header.frames == 1;
  });
}

void sortByInstance(std::vector<ScanImage>& images) {
  std::stable_sort(images.begin(), images.end(), [](const ScanImage& a, const ScanImage& b) {
    if (a.header.instanceNumber != b.header.instanceNumber)
      return a.header.instanceNumber < b.header.instanceNumber;
    return a.header.path < b.header.path;
  });
}

}  // namespace ts::scans
