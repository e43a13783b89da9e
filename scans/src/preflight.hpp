#pragma once
// Byte-level check of a DICOM file before GDCM sees it: every declared
// length must fit in the file, sequences must nest properly, the file must
// look like DICOM at all. GDCM may allocate a declared length blindly or
// print to stderr on garbage; this walker never allocates more than a few
// bytes and never trusts a length it has not checked against the file size.
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/result.hpp"

namespace ts::scans::detail {

struct PreflightInfo {
  std::uint64_t fileSize = 0;
  bool hasPreamble = false;
  bool hasMeta = false;
  std::string transferSyntaxUid;  // from the meta header; "" when no meta
  bool deflated = false;          // dataset not walked (compressed stream)
  bool hasPixelData = false;
  bool pixelDataEncapsulated = false;
  std::uint64_t pixelDataLength = 0;      // native Pixel Data value length
  bool hasNumberOfFrames = false;         // (0028,0008) at the top level
  bool hasGridFrameOffsetVector = false;  // (3004,000C) at the top level
  bool hasRescaleIntercept = false;       // (0028,1052) at the top level
  bool hasRescaleSlope = false;           // (0028,1053) at the top level
};

// Returns the reason without the file name (the caller prefixes it).
Result<PreflightInfo> preflight(const std::filesystem::path& path);

}  // namespace ts::scans::detail
