#pragma once
// Two-step decoding so a series can decode each slice straight into the
// volume's memory: open (parse + validate sizes), then decode into a buffer.
#include <gdcmImageReader.h>

#include <memory>
#include <sstream>

#include "preflight.hpp"
#include "scans/scan_image.hpp"

namespace ts::scans::detail {

struct OpenedImage {
  // The reader's input when it is not the file itself (see openImage); declared first
  // so that it outlives the reader.
  std::unique_ptr<std::stringstream> repaired;
  std::unique_ptr<gdcm::ImageReader> reader;
  ScanHeader header;
  PreflightInfo pre;
  // Samples per pixel after conversion (palette and YBR become RGB).
  [[nodiscard]] unsigned outputSamples() const;
};

struct DecodeInfo {
  unsigned samples = 1;
  unsigned sampleBits = 0;
  bool anyPadding = false;
};

// Reads and validates the file; no pixel decoding yet. Errors name the file.
Result<OpenedImage> openImage(const std::filesystem::path& path);

// Decodes into `values` (rows×columns×frames×outputSamples floats) and, when
// not null and the file declares padding, `padding` (one byte per pixel).
Status decodeInto(OpenedImage& image, float* values, std::uint8_t* padding, DecodeInfo& info);

}  // namespace ts::scans::detail
