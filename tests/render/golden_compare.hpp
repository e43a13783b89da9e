#pragma once
// Golden-frame comparison for the render tests: a rendered frame against its
// reference PNG in tests/golden/, decided by OpenImageIO's
// ImageBufAlgo::compare with the tolerance kept beside the reference
// (tests/golden/<name>.json). See docs/TESTING.md, "Golden frames".
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

#include "core/result.hpp"

namespace ts::testing {

// All values in OIIO's 0..1 units (1/255 = one 8-bit level).
struct GoldenTolerance {
  double maxAbsDiff = 0;          // no channel of any pixel may differ by more
  double maxFailingFraction = 0;  // of all pixels, at most this share may fail
  double failThreshold = 0;       // a pixel fails when a channel differs by more
};

// Reads {"max_abs_diff": .., "max_failing_fraction": .., "fail_threshold": ..};
// every key required, each in [0, 1], fail_threshold <= max_abs_diff.
Result<GoldenTolerance> readTolerance(const std::filesystem::path& file);

// An 8-bit RGB ImageBuf (the layout of the reference PNGs) from a BGR8 frame.
OIIO::ImageBuf toImageBuf(const cv::Mat& bgr);

struct GoldenVerdict {
  bool passed = false;
  std::string summary;  // figures against the tolerance, one line
};

// Compares `actual` with `reference` (same size and channels, else it fails).
GoldenVerdict compareToReference(const OIIO::ImageBuf& actual, const OIIO::ImageBuf& reference,
                                 const GoldenTolerance& tolerance);

// Writes <dir>/<name>.actual.png and <dir>/<name>.diff.png (|actual -
// reference| amplified kDiffGain times, so one-level differences show).
struct FailureImages {
  std::filesystem::path actual, diff;
};
inline constexpr float kDiffGain = 16.0f;
Result<FailureImages> writeFailureImages(const OIIO::ImageBuf& actual, const OIIO::ImageBuf& reference,
                                         const std::filesystem::path& dir, const std::string& name);

// The tolerance a new reference gets (tools/update-golden writes the same).
inline constexpr const char* kDefaultTolerance =
    R"({ "max_abs_diff": 0.02, "max_failing_fraction": 0.0005, "fail_threshold": 0.006 })";

// The whole golden check of one frame: reads <goldenDir>/<name>.png and
// <name>.json, compares, and on failure writes the actual and diff images into
// failureDir and names both paths in the message. A missing reference fails
// with a message telling to run tools/update-golden. On success, stale failure
// images of this name are removed. With TOOLSIGHT_UPDATE_GOLDEN=1 it writes
// the frame as the reference instead (see tools/update-golden) and passes.
::testing::AssertionResult matchesGolden(const cv::Mat& bgr, const std::filesystem::path& goldenDir,
                                         const std::string& name, const std::filesystem::path& failureDir);

}  // namespace ts::testing
