#pragma once
#include <gdcmFile.h>

#include <filesystem>

#include "preflight.hpp"
#include "scans/scan_image.hpp"

namespace ts::scans::detail {

// Fills a ScanHeader from a parsed file; validates the Image Pixel module.
// The reason carries no file name (the caller prefixes it).
Result<ScanHeader> headerFromFile(const gdcm::File& file, const std::filesystem::path& path,
                                  bool hasPixelData);

// The header of a file that passed the pre-flight, parsed up to Pixel Data and
// validated; the reason starts with the file name.
Result<ScanHeader> readHeaderAfterPreflight(const std::filesystem::path& path, const PreflightInfo& pre);

}  // namespace ts::scans::detail
