// precheckMarkup*: the size, binary and nesting limits checked before a YAML,
// XML or JSON file reaches OpenCV's recursive FileStorage parser.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/markup_precheck.hpp"

namespace ts {
namespace {

std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

// The file OpenCV 4.6 writes for a camera matrix and five coefficients.
const std::string kOpenCvYaml =
    "%YAML:1.0\n---\n"
    "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
    "   data: [ 500., 0., 320., 0., 500., 240., 0., 0., 1. ]\n"
    "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n"
    "   data: [ -0.28, 0.08, 0.001, -0.002, 0.01 ]\n"
    "fov_center: [ 320., 240. ]  # px\n";
const std::string kOpenCvXml =
    "<?xml version=\"1.0\"?>\n<opencv_storage>\n"
    "<camera_matrix type_id=\"opencv-matrix\">\n  <rows>3</rows>\n  <cols>3</cols>\n  <dt>d</dt>\n"
    "  <data>\n    500. 0. 320. 0. 500. 240. 0. 0. 1.</data></camera_matrix>\n"
    "<!-- <a><b><c> inside a comment -->\n<empty/>\n</opencv_storage>\n";
const std::string kOpenCvJson =
    "{\n    \"camera_matrix\": {\n        \"type_id\": \"opencv-matrix\",\n        \"rows\": 3,\n"
    "        \"cols\": 3,\n        \"dt\": \"d\",\n        \"data\": [ 500., 0., 320., 0., 500., 240., 0., "
    "0., 1. ]\n"
    "    }\n}\n";

TEST(MarkupPrecheck, CalibrationFilesInEveryFormatPass) {
  for (const std::string* text : {&kOpenCvYaml, &kOpenCvXml, &kOpenCvJson}) {
    const Status s = precheckMarkupText(*text, "cam");
    EXPECT_TRUE(s.ok()) << s.message() << "\n" << *text;
  }
}

TEST(MarkupPrecheck, FiftyThousandNestedBracketsAreRefusedWithTheirLine) {
  const Status s = precheckMarkupText("%YAML:1.0\n---\nk: " + std::string(50000, '['), "deep.yml");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "deep.yml: line 3: nested deeper than 64 levels");
}

TEST(MarkupPrecheck, SixtyFourLevelsPassAndSixtyFiveDoNot) {
  // A top-level key is one level, so 63 brackets under it make 64.
  EXPECT_TRUE(precheckMarkupText("k: " + std::string(63, '[') + std::string(63, ']'), "f").ok());
  EXPECT_FALSE(precheckMarkupText("k: " + std::string(64, '[') + std::string(64, ']'), "f").ok());
  // JSON: the outer object is the first level.
  EXPECT_TRUE(precheckMarkupText(repeat("{\"a\":", 64) + "1" + std::string(64, '}'), "f").ok());
  EXPECT_FALSE(precheckMarkupText(repeat("{\"a\":", 65) + "1" + std::string(65, '}'), "f").ok());
}

TEST(MarkupPrecheck, BlockIndentationAndDashesCountAsLevels) {
  std::string keys;  // 70 mappings, each indented one column deeper
  for (int i = 0; i < 70; ++i) keys += std::string(static_cast<std::size_t>(i), ' ') + "k:\n";
  const Status s = precheckMarkupText(keys, "indent.yml");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "indent.yml: line 65: nested deeper than 64 levels");

  EXPECT_FALSE(precheckMarkupText(repeat("- ", 70) + "1\n", "dashes.yml").ok());
  // Compact sequences (`key:` then `- ` at its column) are children of the key.
  std::string compact;
  for (int i = 0; i < 40; ++i) compact += std::string(static_cast<std::size_t>(2 * i), ' ') + "- k:\n";
  EXPECT_FALSE(precheckMarkupText(compact, "compact.yml").ok());
  // Siblings at one column never add up.
  EXPECT_TRUE(precheckMarkupText(repeat("k: 1\n- 2\n", 500), "flat.yml").ok());
}

TEST(MarkupPrecheck, BracketsInStringsAndCommentsDoNotCount) {
  const std::string brackets(100, '[');
  EXPECT_TRUE(
      precheckMarkupText("a: \"" + brackets + "\"\nb: '" + brackets + "'\n# " + brackets + "\n", "f").ok());
  EXPECT_TRUE(precheckMarkupText("a: 'it''s " + brackets + "'\nb: \"\\\"" + brackets + "\"\n", "f").ok());
  // A quote inside a plain scalar opens no string: the brackets after it count.
  EXPECT_FALSE(precheckMarkupText("a: it's" + brackets + "\n", "f").ok());
}

// Found by fuzzing (corpus calibration_yaml/second_document_dash.yml): OpenCV's
// YAML reader spins forever on a '-' after its first document, so a "%YAML"
// file is one document with a block top level at column 0.
TEST(MarkupPrecheck, AYamlFileIsOneDocumentWithABlockTopLevel) {
  const auto reason = [](const std::string& text) {
    const Status s = precheckMarkupText(text, "cam.yml");
    return s ? std::string("accepted") : s.error().message;
  };
  EXPECT_EQ(reason(kOpenCvYaml), "accepted");
  EXPECT_EQ(reason("%YAML:1.0\n# written by hand\n\na: 1\n- b\n...\n\n# end\n"), "accepted");
  EXPECT_EQ(
      reason("%YAML:1.\n----i\n-\n"),
      "cam.yml: line 2: text after the YAML document marker '---' (the top level starts on the next line)");
  EXPECT_EQ(reason("%YAML:1.0\n---\na: 1\n...\n-\n"),
            "cam.yml: line 5: text after the YAML document's end marker '...' (one document per file)");
  EXPECT_EQ(reason("%YAML:1.0\na: 1\n...--\n"),
            "cam.yml: line 3: text after the YAML document's end marker '...'");
  EXPECT_EQ(reason("%YAML:1.0\n---\na: 1\n---\nb: 2\n"),
            "cam.yml: line 4: a second YAML document ('---'; one document per file)");
  EXPECT_EQ(
      reason("%YAML:1.0\n---\n{a: 1}xyz-\n"),
      "cam.yml: line 3: the top level of the YAML document is a flow collection (expected key: value lines)");
  EXPECT_EQ(reason("%YAML:1.0\n  a: 1\n"),
            "cam.yml: line 2: the top level of the YAML document is indented (it starts at column 0)");
  // Without the signature OpenCV reads no YAML document loop: not this rule's.
  EXPECT_EQ(reason("a: 1\n...\n-\n"), "accepted");
}

TEST(MarkupPrecheck, DeepXmlIsRefusedWithItsLine) {
  const std::string xml = "<?xml version=\"1.0\"?>\n" + repeat("<a x=\"1\">\n", 70);
  const Status s = precheckMarkupText(xml, "deep.xml");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "deep.xml: line 66: nested deeper than 64 levels");
  EXPECT_TRUE(precheckMarkupText(repeat("<a/>\n", 1000) + repeat("<b></b>", 1000), "flat.xml").ok());
}

TEST(MarkupPrecheck, BinaryAndOversizedInputsAreRefused) {
  Status s = precheckMarkupText(std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16), "x.png");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "x.png: binary data (a NUL byte at offset 8), not a YAML, XML or JSON text file");
  s = precheckMarkupText(std::string(101, 'a'), "big.yml", MarkupLimits{.maxBytes = 100, .maxDepth = 64});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "big.yml: 101 bytes, over the limit of 100 bytes for a YAML, XML or JSON file");
}

TEST(MarkupPrecheck, FilesAreCheckedBeforeBeingRead) {
  const auto dir = std::filesystem::temp_directory_path() / "toolsight_markup_precheck";
  std::filesystem::create_directories(dir);
  const auto big = dir / "big.yml";
  std::ofstream(big) << std::string(2000, ' ');
  Status s = precheckMarkupFile(big, MarkupLimits{.maxBytes = 1000, .maxDepth = 64});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(),
            big.string() + ": 2000 bytes, over the limit of 1000 bytes for a YAML, XML or JSON file");
  s = precheckMarkupFile(dir);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), dir.string() + ": not a regular file");
  s = precheckMarkupFile(dir / "missing.yml");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), (dir / "missing.yml").string() + ": no such file");
  const auto good = dir / "cam.yml";
  std::ofstream(good) << kOpenCvYaml;
  EXPECT_TRUE(precheckMarkupFile(good).ok());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ts
