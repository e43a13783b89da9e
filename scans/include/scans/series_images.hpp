#pragma once
// The images of one catalogued series read one by one, so that a file that
// fails is reported by itself, and the test that says whether they form a
// volume of parallel slices (`scan info`, `scan export`).
#include <vector>

#include "scans/catalogue.hpp"
#include "scans/scan_image.hpp"

namespace ts::scans {

struct SeriesImages {
  std::vector<ScanImage> images;  // in the series' file order
  std::vector<LoadError> errors;  // one per file that could not be read
};

// Reads every file of `series`; never fails as a whole.
SeriesImages readSeriesImages(const CatalogueSeries& series);

// True when buildSeriesVolume applies: at least one image, every image a
// single grey frame with Image Position and Image Orientation (Patient).
bool formsSliceVolume(const std::vector<ScanImage>& images);

// Images without positions (X-ray) in display order: InstanceNumber, then
// file name (stable).
void sortByInstance(std::vector<ScanImage>& images);

}  // namespace ts::scans
