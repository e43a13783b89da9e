#pragma once
// Writes a ScanImage back to a DICOM Part 10 file with GDCM, in one of the
// three native transfer syntaxes. Used by the phantom and by tests that need
// files of a particular kind (MONOCHROME1, 32-bit signed, multi-frame, RGB,
// big endian, RT dose, ...).
#include <filesystem>
#include <string>

#include "core/result.hpp"
#include "scans/scan_image.hpp"

namespace ts::scans {

struct DicomWriteOptions {
  std::string patientName = "PHANTOM^TOOLSIGHT";
  std::string patientId = "TS-PHANTOM-0001";
  std::string frameOfReferenceUid;  // written with the geometry when not empty
  std::string windowExplanation;    // (0028,1055), e.g. "ABDOMEN\BONE"
  std::string extraWindowCentre;    // further pairs after the header's window, e.g. "400"
  std::string extraWindowWidth;     // e.g. "1800"
  std::string imageType = "ORIGINAL\\PRIMARY";
  std::string viewPosition;        // DX: "AP", "LL"
  std::string patientOrientation;  // DX: "L\F"
  // Explicit VR Little Endian (default), Implicit VR Little Endian
  // (kImplicitVrLittleEndian) or Explicit VR Big Endian (kExplicitVrBigEndian).
  std::string transferSyntaxUid = "1.2.840.10008.1.2.1";
};

inline constexpr const char* kImplicitVrLittleEndian = "1.2.840.10008.1.2";
inline constexpr const char* kExplicitVrLittleEndian = "1.2.840.10008.1.2.1";
inline constexpr const char* kExplicitVrBigEndian = "1.2.840.10008.1.2.2";

// Stored value = (value / doseGridScaling - intercept) / slope, rounded
// (doseGridScaling 1 unless set); padding pixels get the header's
// paddingValue. Values that do not fit Bits Stored are an error. Samples
// wider than 8 bits are written as big-endian values of Bits Allocated in
// Explicit VR Big Endian.
// Writes to `path` via a temporary name and a rename.
Status writeScanImage(const ScanImage& image, const std::filesystem::path& path,
                      const DicomWriteOptions& options = {});

}  // namespace ts::scans
