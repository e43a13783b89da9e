#pragma once
#include <gdcmFile.h>

#include <filesystem>

#include "scans/scan_image.hpp"

namespace ts::scans::detail {

// Fills a ScanHeader from a parsed file; validates the Image Pixel module.
// The reason carries no file name (the caller prefixes it).
Result<ScanHeader> headerFromFile(const gdcm::File& file, const std::filesystem::path& path,
                                  bool hasPixelData);

}  // namespace ts::scans::detail
