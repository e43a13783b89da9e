// The --calibration reader runs the markup pre-check before
// OpenCV's FileStorage: a file nested 50 000 levels deep (which overflowed
// FileStorage's recursion and crashed `track` and `sim`) is one error line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "app/camera/camera_file.hpp"

namespace ts {
namespace {

std::filesystem::path writeDeepYaml() {
  const auto dir = std::filesystem::temp_directory_path() / "toolsight_calibration_precheck";
  std::filesystem::create_directories(dir);
  const auto file = dir / "deep.yml";
  std::ofstream(file) << "%YAML:1.0\n---\ncamera_matrix: " << std::string(50000, '[') << "\n";
  return file;
}

TEST(CalibrationPrecheck, FiftyThousandNestedBracketsAreAnErrorForBothReaders) {
  const auto file = writeDeepYaml();
  const std::string expected = file.string() + ": line 3: nested deeper than 64 levels";
  const auto model = camera::loadCameraModel(file);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.message(), expected);
}

TEST(CalibrationPrecheck, BinaryFilesAreRefusedBeforeOpenCvSeesThem) {
  const auto file = std::filesystem::temp_directory_path() / "toolsight_calibration_precheck" / "cam.png";
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16);
  const auto model = camera::loadCameraModel(file);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.message(),
            file.string() + ": binary data (a NUL byte at offset 8), not a YAML, XML or JSON text file");
}

// OpenCV's parse errors are several lines (what()); the reader gives one.
TEST(CalibrationPrecheck, SyntaxErrorsAreOneLine) {
  const auto file = std::filesystem::temp_directory_path() / "toolsight_calibration_precheck" / "indent.yml";
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << "%YAML:1.0\n---\ncamera_matrix: !!opencv-matrix\n   rows: 3\n  cols: 3\n";
  const auto model = camera::loadCameraModel(file);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.message().find('\n'), std::string::npos) << model.message();
}

}  // namespace
}  // namespace ts
