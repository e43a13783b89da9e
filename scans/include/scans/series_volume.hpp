#pragma once
// A series of parallel slices as one volume in patient space (LPS, mm).
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "scans/scan_image.hpp"

namespace ts::scans {

// Voxels are float modality values (HU for CT), x fastest, then y, then z:
//   value(i, j, k) = voxels[(k * rows + j) * columns + i]
// i = column index, j = row index, k = slice index (0..N-1 in increasing
// position along the slice normal row × column).
// indexToPatient maps (i, j, k, 1) to LPS mm at voxel centres:
//   p = origin + i·Δx·rowDir + j·Δy·colDir + k·step
// where `step` is the measured slice-to-slice offset (parallel to the normal
// unless the gantry was tilted, in which case the matrix is a shear).
struct SeriesVolume {
  std::string seriesInstanceUid;
  std::string modality;
  std::string seriesDescription;
  unsigned columns = 0;                          // size x
  unsigned rows = 0;                             // size y
  unsigned slices = 0;                           // size z
  std::array<double, 3> spacing{1.0, 1.0, 1.0};  // x, y, z (mm); z = |step| (mean gap)
  std::array<double, 3> origin{0.0, 0.0, 0.0};   // centre of voxel (0,0,0), LPS mm
  std::array<double, 3> rowDirection{1.0, 0.0, 0.0};
  std::array<double, 3> columnDirection{0.0, 1.0, 0.0};
  std::array<double, 3> normal{0.0, 0.0, 1.0};     // rowDirection × columnDirection
  std::array<double, 3> sliceStep{0.0, 0.0, 1.0};  // mm between consecutive slices
  std::array<double, 16> indexToPatient{};         // row-major 4×4
  std::vector<float> voxels;
  // Padding voxels (from Pixel Padding Value) are stored as `paddingFill`
  // (the smallest real value), flagged here (1 = padding); empty when none.
  std::vector<std::uint8_t> padding;
  float paddingFill = 0.0f;
  std::optional<Window> window;              // first slice's file window
  bool invertedForDisplay = false;           // MONOCHROME1
  std::vector<std::string> sopInstanceUids;  // in slice order
  std::vector<std::filesystem::path> files;  // in slice order
  std::vector<std::string> warnings;         // non-uniform spacing, gantry tilt

  [[nodiscard]] std::size_t voxelCount() const { return static_cast<std::size_t>(columns) * rows * slices; }
  [[nodiscard]] float at(unsigned i, unsigned j, unsigned k) const {
    return voxels[(static_cast<std::size_t>(k) * rows + j) * columns + i];
  }
  // LPS position of voxel (i, j, k) (fractional indices allowed).
  [[nodiscard]] std::array<double, 3> patientPosition(double i, double j, double k) const;
};

// Builds a volume from already-decoded single-frame grey images of one
// series (any order). Refuses mixed orientations, sizes, pixel spacings or
// duplicate positions; warns (SeriesVolume::warnings + log) on non-uniform
// spacing and gantry tilt.
Result<SeriesVolume> buildSeriesVolume(std::vector<ScanImage> images);

// Reads the files (one series; headers first, sizes checked against the
// 2 GiB limit before any pixel is decoded) and builds the volume. Files whose
// SeriesInstanceUID differs from the first file's are an error.
Result<SeriesVolume> loadSeriesVolume(const std::vector<std::filesystem::path>& files);

// 16-bit view for GPU upload: modality = u16 * slope + intercept. Exact
// (slope 1) when all values are integers spanning at most 65536 levels.
struct Volume16 {
  std::vector<std::uint16_t> voxels;  // same layout as SeriesVolume::voxels
  double slope = 1.0;
  double intercept = 0.0;
  bool exact = false;
};
Volume16 toUint16(const SeriesVolume& volume);

ValueStats computeStats(const SeriesVolume& volume);

}  // namespace ts::scans
