// Every transfer syntax GDCM decodes: phantom slices re-encoded by GDCM and
// read back (exact for lossless), plus files without preamble / meta header.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scan_test_support.hpp"
#include "scans/scan_image.hpp"

namespace ts::scans {
namespace {
namespace fs = std::filesystem;

struct SyntaxCase {
  const char* uid;
  const char* label;
  bool lossless;
};

class TransferSyntaxTest : public ::testing::TestWithParam<SyntaxCase> {};

void expectSameValues(const ScanImage& a, const ScanImage& b, double tolerance) {
  ASSERT_EQ(a.values.size(), b.values.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.values.size(); ++i)
    worst = std::max(worst, std::abs(double{a.values[i]} - b.values[i]));
  EXPECT_LE(worst, tolerance);
}

TEST_P(TransferSyntaxTest, ReencodedCtSliceReadsBack) {
  const SyntaxCase c = GetParam();
  const fs::path original = test::phantomDir() / "CT" / "CT0040";
  const fs::path dir = test::tempDir(std::string("ts-") + c.label);
  const fs::path encoded = dir / "slice";
  ASSERT_EQ(test::reencode(original, encoded, c.uid), "");
  auto a = readScanImage(original);
  auto b = readScanImage(encoded);
  ASSERT_TRUE(a.ok()) << a.message();
  ASSERT_TRUE(b.ok()) << b.message();
  EXPECT_EQ(b->header.transferSyntaxUid, c.uid);
  EXPECT_EQ(b->header.rows, 256u);
  EXPECT_EQ(b->header.rescaleIntercept, -1024.0);
  // Lossless: bit-exact modality values, padding flags included.
  expectSameValues(*a, *b, c.lossless ? 0.0 : 40.0);
  if (c.lossless) {
    EXPECT_EQ(a->padding, b->padding);
  }
}

TEST_P(TransferSyntaxTest, ReencodedDxImageReadsBack) {
  const SyntaxCase c = GetParam();
  const fs::path original = test::phantomDir() / "DX" / "DX0003";  // 8-bit
  const fs::path dir = test::tempDir(std::string("tsdx-") + c.label);
  const fs::path encoded = dir / "dx";
  ASSERT_EQ(test::reencode(original, encoded, c.uid), "");
  auto a = readScanImage(original);
  auto b = readScanImage(encoded);
  ASSERT_TRUE(a.ok()) << a.message();
  ASSERT_TRUE(b.ok()) << b.message();
  expectSameValues(*a, *b, c.lossless ? 0.0 : 12.0);
}

INSTANTIATE_TEST_SUITE_P(Syntaxes, TransferSyntaxTest,
                         ::testing::Values(SyntaxCase{"1.2.840.10008.1.2", "implicit", true},
                                           SyntaxCase{"1.2.840.10008.1.2.2", "bigendian", true},
                                           SyntaxCase{"1.2.840.10008.1.2.1.99", "deflated", true},
                                           SyntaxCase{"1.2.840.10008.1.2.5", "rle", true},
                                           SyntaxCase{"1.2.840.10008.1.2.4.70", "jpeglossless", true},
                                           SyntaxCase{"1.2.840.10008.1.2.4.57", "jpeglossless14", true},
                                           SyntaxCase{"1.2.840.10008.1.2.4.80", "jpegls", true},
                                           SyntaxCase{"1.2.840.10008.1.2.4.90", "j2klossless", true},
                                           SyntaxCase{"1.2.840.10008.1.2.4.91", "j2k", false}),
                         [](const ::testing::TestParamInfo<SyntaxCase>& p) {
                           return std::string(p.param.label);
                         });

TEST(TransferSyntax, JpegBaselineOn8BitImage) {
  const fs::path original = test::phantomDir() / "DX" / "DX0003";
  const fs::path dir = test::tempDir("jpeg-baseline");
  ASSERT_EQ(test::reencode(original, dir / "dx", "1.2.840.10008.1.2.4.50"), "");
  auto a = readScanImage(original);
  auto b = readScanImage(dir / "dx");
  ASSERT_TRUE(a.ok()) << a.message();
  ASSERT_TRUE(b.ok()) << b.message();
  EXPECT_EQ(b->header.transferSyntaxUid, "1.2.840.10008.1.2.4.50");
  expectSameValues(*a, *b, 24.0);  // lossy, 8-bit
  // Mean preserved closely: the image is not garbled.
  EXPECT_NEAR(computeStats(*a).mean, computeStats(*b).mean, 1.0);
}

// Explicit VR little endian data set without the 128-byte preamble, and
// without preamble and meta header (implicit VR little endian, as old files).
TEST(TransferSyntax, FilesWithoutPreambleOrMeta) {
  const fs::path dir = test::tempDir("nopreamble");
  const fs::path implicitFile = dir / "implicit";
  ASSERT_EQ(test::reencode(test::phantomDir() / "CT" / "CT0020", implicitFile, "1.2.840.10008.1.2"), "");
  auto reference = readScanImage(implicitFile);
  ASSERT_TRUE(reference.ok()) << reference.message();

  const auto bytes = test::readBytes(implicitFile);
  ASSERT_GT(bytes.size(), 200u);
  ASSERT_EQ(std::string(bytes.begin() + 128, bytes.begin() + 132), "DICM");
  // Without preamble: meta header first.
  test::writeBytes(dir / "nopreamble", std::vector<unsigned char>(bytes.begin() + 132, bytes.end()));
  // Without meta: skip group 0002 using its group length (0002,0000) UL.
  const std::uint32_t groupLength =
      bytes[140] | (bytes[141] << 8) | (bytes[142] << 16) | (static_cast<std::uint32_t>(bytes[143]) << 24);
  const std::size_t dataStart = 144 + groupLength;
  ASSERT_LT(dataStart, bytes.size());
  test::writeBytes(dir / "nometa", std::vector<unsigned char>(
                                       bytes.begin() + static_cast<std::ptrdiff_t>(dataStart), bytes.end()));

  for (const char* name : {"nopreamble", "nometa"}) {
    auto im = readScanImage(dir / name);
    ASSERT_TRUE(im.ok()) << name << ": " << im.message();
    EXPECT_EQ(im->values, reference->values) << name;
    EXPECT_EQ(im->header.sopInstanceUid, reference->header.sopInstanceUid) << name;
  }
}

}  // namespace
}  // namespace ts::scans
