#pragma once
// What `toolsight scan info` prints, as data: the JSON description of one
// image, of one catalogued series and of a whole catalogue (keys listed in
// docs/SCANS.md), and the plain-text listing made from that JSON. The CLI
// only reads, calls and prints.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scans/catalogue.hpp"
#include "scans/scan_image.hpp"

namespace ts::scans {

// Keys keep their insertion order, the order the user reads them in.
using InfoJson = nlohmann::ordered_json;

// One decoded image: header fields, the default window and where it came
// from ("file", "voi_lut", "min_max"), value statistics (padding excluded;
// Gy for an RT dose grid, whose dose_grid_scaling is given), geometry keys
// only where the file has them.
InfoJson imageInfo(const ScanImage& image);

// One series: its catalogue fields, then its images read one by one. A
// volume of parallel slices gives size, spacing, origin, orientation,
// statistics and warnings; otherwise (X-ray, colour, multi-frame, or files
// that failed) statistics over the images read, null geometry, and
// volume_error when a file failed or the volume was refused. The files that
// failed are appended to `errors`.
InfoJson seriesInfo(const CatalogueSeries& series, std::vector<LoadError>& errors);

// A catalogue: path, dicomdir, the menu's categories (X-ray, CT, MRI, Other;
// empty ones left out), the studies with their series (seriesInfo), and
// every file that could not be read, the catalogue's own errors first. Every
// series (in a study and in a category) leads with "index", its place in
// Catalogue::allSeries(): the N that `--series N` of scan export/view picks.
InfoJson catalogueInfo(const Catalogue& catalogue);

// imageInfo as "key value" lines, keys padded to 22 columns; strings bare,
// other values as JSON.
std::string imageInfoText(const InfoJson& image);

// catalogueInfo as a summary line, one line per series ([index], category,
// date, modality, description, image count, voxels), its volume error and
// warnings indented below, then one "error:" line per unreadable file.
std::string catalogueInfoText(const InfoJson& catalogue);

}  // namespace ts::scans
