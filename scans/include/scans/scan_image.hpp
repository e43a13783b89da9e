#pragma once
// One DICOM image object (single- or multi-frame) decoded to modality values.
// See docs/SCANS.md for the data model and the error policy.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace ts::scans {

// Window (VOI) in modality units: DICOM PS3.3 C.11.2.1.2 linear function.
struct Window {
  double centre = 0.0;
  double width = 1.0;
};

// A VOI LUT (0028,3010), first item: maps modality value v to
// data[clamp(v - firstMapped, 0, n-1)], output range 0 .. 2^bits-1.
struct VoiLut {
  double firstMapped = 0.0;
  unsigned bits = 16;
  std::vector<std::uint16_t> data;
};

// Plane geometry of the first frame. Patient coordinates are DICOM LPS, mm.
struct PlaneGeometry {
  bool hasPosition = false;                              // ImagePositionPatient present
  bool hasOrientation = false;                           // ImageOrientationPatient present
  std::array<double, 3> position{0.0, 0.0, 0.0};         // centre of pixel (0,0)
  std::array<double, 3> rowDirection{1.0, 0.0, 0.0};     // along a row (increasing column index)
  std::array<double, 3> columnDirection{0.0, 1.0, 0.0};  // down a column (increasing row index)
  // Distance between centres of adjacent columns (x) and rows (y), mm.
  // DICOM PixelSpacing is [row spacing, column spacing] = [y, x].
  double spacingX = 1.0;
  double spacingY = 1.0;
  bool hasSpacing = false;
  double sliceThickness = 0.0;
};

// Everything read from the header; no pixel values. Never holds patient
// name or ID (they are not read at all).
struct ScanHeader {
  std::filesystem::path path;
  std::string sopClassUid;
  std::string sopInstanceUid;
  std::string studyInstanceUid;
  std::string seriesInstanceUid;
  std::string modality;
  std::string studyDescription;
  std::string seriesDescription;
  std::string studyDate;  // YYYYMMDD as in the file ("" when absent)
  std::string studyTime;
  std::string seriesDate;
  std::string seriesTime;
  std::string contentDate;
  int seriesNumber = 0;
  int instanceNumber = 0;

  std::string transferSyntaxUid;
  std::string transferSyntaxName;
  std::string photometric;  // as stored in the file, e.g. "MONOCHROME1", "YBR_FULL_422"

  unsigned rows = 0;
  unsigned columns = 0;
  unsigned frames = 1;
  unsigned samplesPerPixel = 1;
  unsigned bitsAllocated = 0;
  unsigned bitsStored = 0;
  unsigned highBit = 0;
  bool pixelSigned = false;
  unsigned planarConfiguration = 0;

  double rescaleSlope = 1.0;
  double rescaleIntercept = 0.0;
  // Dose Grid Scaling (3004,000E) of an RT Dose (modality RTDOSE): dose in
  // Dose Units (Gy) per modality unit. Absent for other modalities.
  std::optional<double> doseGridScaling;
  std::optional<Window> window;  // first centre/width pair in the file
  std::optional<VoiLut> voiLut;
  // Pixel Padding Value (0028,0120) and Range Limit (0028,0121), stored values.
  std::optional<double> paddingValue;
  std::optional<double> paddingRangeLimit;

  PlaneGeometry geometry;
  // Enhanced multi-frame images (Enhanced CT/MR): per frame, from the Per-frame
  // Functional Groups, the Image Position (Patient) of its pixel (0,0) and its
  // Rescale Slope/Intercept; empty when the file has no such groups.
  std::vector<std::array<double, 3>> framePositions;
  std::vector<std::array<double, 2>> frameRescale;  // {slope, intercept}
  bool frameOrientationsDiffer = false;             // per-frame Image Orientation not all equal
  // Set only on the per-frame views series assembly makes of a multi-frame file:
  // the frame of `path` this header stands for.
  std::optional<unsigned> frameOfFile;

  // Display convention: MONOCHROME1 shows high values dark.
  [[nodiscard]] bool invertedForDisplay() const { return photometric == "MONOCHROME1"; }
  [[nodiscard]] bool isColour() const { return samplesPerPixel == 3 || photometric == "PALETTE COLOR"; }
  // Factor from modality values (stored × slope + intercept) to the values a
  // ScanImage holds: Dose Grid Scaling for RT Dose, else 1.
  [[nodiscard]] double valueScale() const { return doseGridScaling.value_or(1.0); }
  // Series/study date for ordering: SeriesDate, else StudyDate, else ContentDate.
  [[nodiscard]] std::string bestDate() const;
};

// A decoded image. Grey images hold modality values (stored × slope +
// intercept, e.g. HU for CT; for RT Dose times Dose Grid Scaling, i.e. Gy);
// colour images hold R,G,B samples after
// conversion to RGB (no rescale), interleaved.
struct ScanImage {
  ScanHeader header;
  unsigned samples = 1;     // 1 (grey) or 3 (RGB) per pixel after conversion
  unsigned sampleBits = 0;  // significant bits of the decoded samples (colour: 8 or 16 after a palette)
  // frames × rows × columns × samples, row-major, frame slowest.
  std::vector<float> values;
  // Same layout with one entry per pixel (not per sample); 1 = padding.
  // Empty when the file declares no pixel padding.
  std::vector<std::uint8_t> padding;

  [[nodiscard]] std::size_t pixelsPerFrame() const {
    return static_cast<std::size_t>(header.rows) * header.columns;
  }
  [[nodiscard]] bool isPadding(std::size_t pixelIndex) const {
    return !padding.empty() && padding[pixelIndex] != 0;
  }
};

struct ValueStats {
  double min = 0.0;
  double max = 0.0;
  double mean = 0.0;
  std::size_t count = 0;  // samples counted (padding excluded)
};

// Statistics over all frames (all R,G,B samples for colour), padding excluded.
ValueStats computeStats(const ScanImage& image);

// The window to display `image` with: the file's first pair, else one that
// spans the VOI LUT's input range, else min..max of the values.
Window defaultWindow(const ScanImage& image);

// Reads the header only (stops before Pixel Data). Validates the byte
// structure first, so garbage never reaches GDCM's decoder.
Result<ScanHeader> readScanHeader(const std::filesystem::path& path);

// Reads and decodes the whole image. Errors name the file and the reason:
//   "ct/IM7: Pixel Data is 8130 bytes, Rows×Columns×Frames×BitsAllocated needs 8192".
Result<ScanImage> readScanImage(const std::filesystem::path& path);

// Largest decoded image or volume accepted (bytes of float samples).
inline constexpr std::uint64_t kMaxDecodedBytes = 2ull << 30;  // 2 GiB

}  // namespace ts::scans
