// Native Pixel Data byte order: every transfer syntax the writer writes ×
// Bits Allocated 8/16/32 × signed/unsigned × 1/3 samples round-trips through
// the writer and the reader; the file's Pixel Data bytes are checked against
// hand-encoded little/big-endian bytes (and once against dcmdump), so writer
// and reader cannot agree on a wrong order. Also the Pixel Data length rule
// (trailing padding accepted, shortfall refused) and RT Dose Grid Scaling.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include "core/log.hpp"
#include "scan_test_support.hpp"
#include "scans/dicom_writer.hpp"
#include "scans/scan_image.hpp"

namespace ts::scans {
namespace {
namespace fs = std::filesystem;

struct Syntax {
  const char* uid;
  const char* label;
  bool bigEndian;
};
void PrintTo(const Syntax& s, std::ostream* os) { *os << s.label; }
const Syntax kSyntaxes[] = {{kImplicitVrLittleEndian, "ImplicitLE", false},
                            {kExplicitVrLittleEndian, "ExplicitLE", false},
                            {kExplicitVrBigEndian, "ExplicitBE", true}};

// Stored values at the extremes of each type plus values whose bytes all
// differ (0x0102, 0x01020304, 0x00120160), so a byte or word swap shows.
// 32-bit maxima are the largest float-exact values (ScanImage holds floats).
std::vector<std::int64_t> extremes(unsigned bits, bool isSigned) {
  switch (bits * 2 + (isSigned ? 1 : 0)) {
    case 16:
      return {0, 255, 0x12, 0x34, 1, 0x80};
    case 17:
      return {-128, 127, 0x12, -2, 0, 1};
    case 32:
      return {0, 65535, 0x0102, 0xA0B0, 1, 0x8000};
    case 33:
      return {-32768, 32767, 0x0102, -0x5F50, -1, 0};
    case 64:
      return {0, 4294967040LL, 0x00120160, 0x01020304, 1, 0x80000000LL};
    default:
      return {-2147483648LL, 2147483520LL, 0x00120160, -0x01020304, -1, 0};
  }
}

// The bytes of `values` as `bits`-wide two's complement integers, written out
// by hand in the file's byte order.
std::vector<unsigned char> encoded(const std::vector<std::int64_t>& values, unsigned bits, bool bigEndian) {
  std::vector<unsigned char> out;
  const unsigned n = bits / 8;
  for (std::int64_t v : values) {
    const auto u = static_cast<std::uint64_t>(v);
    for (unsigned k = 0; k < n; ++k) {
      const unsigned byte = bigEndian ? n - 1 - k : k;
      out.push_back(static_cast<unsigned char>((u >> (8 * byte)) & 0xFF));
    }
  }
  return out;
}

ScanImage imageOf(unsigned bits, bool isSigned, unsigned samples, const std::vector<std::int64_t>& stored,
                  unsigned columns, unsigned rows, unsigned frames) {
  ScanImage im = test::syntheticSlice(columns, rows, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 1);
  ScanHeader& h = im.header;
  h.modality = "OT";
  h.sopClassUid = "1.2.840.10008.5.1.4.1.1.7";  // Secondary Capture
  h.bitsAllocated = bits;
  h.bitsStored = bits;
  h.highBit = bits - 1;
  h.pixelSigned = isSigned;
  h.frames = frames;
  h.samplesPerPixel = samples;
  h.photometric = samples == 3 ? "RGB" : "MONOCHROME2";
  im.samples = samples;
  im.values.clear();
  for (std::int64_t v : stored) im.values.push_back(static_cast<float>(v));
  return im;
}

// The last `n` bytes of the file: GDCM writes Pixel Data (7FE0,0010) last.
std::vector<unsigned char> fileTail(const fs::path& f, std::size_t n) {
  const auto bytes = test::readBytes(f);
  if (bytes.size() < n) return {};
  return {bytes.end() - static_cast<std::ptrdiff_t>(n), bytes.end()};
}

using EncodingParam = std::tuple<Syntax, unsigned, bool, unsigned>;
class PixelEncoding : public ::testing::TestWithParam<EncodingParam> {};

TEST_P(PixelEncoding, RoundTripsWithTheFileInItsByteOrder) {
  const auto [syntax, bits, isSigned, samples] = GetParam();
  constexpr unsigned kColumns = 4, kRows = 2, kFrames = 2;
  const auto base = extremes(bits, isSigned);
  std::vector<std::int64_t> stored;
  for (std::size_t i = 0; i < std::size_t{kColumns} * kRows * kFrames * samples; ++i)
    stored.push_back(base[(i + i / base.size()) % base.size()]);  // every value next to every other
  const fs::path f = test::tempDir(std::string("enc-") + syntax.label + std::to_string(bits) +
                                   (isSigned ? "s" : "u") + std::to_string(samples)) /
                     "image";
  DicomWriteOptions options;
  options.transferSyntaxUid = syntax.uid;
  ASSERT_TRUE(
      writeScanImage(imageOf(bits, isSigned, samples, stored, kColumns, kRows, kFrames), f, options).ok());

  EXPECT_EQ(fileTail(f, stored.size() * bits / 8), encoded(stored, bits, syntax.bigEndian));

  auto back = readScanImage(f);
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(back->header.transferSyntaxUid, syntax.uid);
  EXPECT_EQ(back->header.bitsAllocated, bits);
  EXPECT_EQ(back->header.pixelSigned, isSigned);
  EXPECT_EQ(back->header.frames, kFrames);
  EXPECT_EQ(back->samples, samples);
  ASSERT_EQ(back->values.size(), stored.size());
  for (std::size_t i = 0; i < stored.size(); ++i)
    EXPECT_EQ(static_cast<double>(back->values[i]), static_cast<double>(stored[i])) << "sample " << i;
}

std::string encodingName(const ::testing::TestParamInfo<EncodingParam>& p) {
  const auto& [syntax, bits, isSigned, samples] = p.param;
  return std::string(syntax.label) + "_" + std::to_string(bits) + (isSigned ? "bitSigned_" : "bitUnsigned_") +
         std::to_string(samples) + "Samples";
}

INSTANTIATE_TEST_SUITE_P(AllNative, PixelEncoding,
                         ::testing::Combine(::testing::ValuesIn(kSyntaxes), ::testing::Values(8u, 16u, 32u),
                                            ::testing::Bool(), ::testing::Values(1u, 3u)),
                         encodingName);

// dcmdump (dcmtk) prints OW as 16-bit words in host order: a 32-bit sample of a
// big-endian file shows its most significant word first.
TEST(PixelEncodingDcmdump, BigEndian32BitSamplesAreBigEndianOnDisk) {
  const fs::path f = test::tempDir("enc-dcmdump") / "dose";
  DicomWriteOptions options;
  options.transferSyntaxUid = kExplicitVrBigEndian;
  const std::vector<std::int64_t> stored = {0x00120160, 0x01020304, 0xFFFFFF00LL, 0};
  ASSERT_TRUE(writeScanImage(imageOf(32, false, 1, stored, 2, 2, 1), f, options).ok());
  std::string out;
  ASSERT_EQ(test::runCommand("dcmdump +L +P 7fe0,0010 '" + f.string() + "'", out), 0) << out;
  EXPECT_NE(out.find("OW 0012\\0160\\0102\\0304\\ffff\\ff00\\0000\\0000"), std::string::npos) << out;
}

// Debug lines logged while `body` runs.
template <typename F>
std::vector<std::string> debugLines(F&& body) {
  std::vector<std::string> lines;
  const log::Level previous = log::level();
  log::setLevel(log::Level::Debug);
  log::setSink([&lines](log::Level l, std::string_view m) {
    if (l == log::Level::Debug) lines.emplace_back(m);
  });
  body();
  log::setSink(nullptr);
  log::setLevel(previous);
  return lines;
}

class PixelDataLength : public ::testing::TestWithParam<Syntax> {
 protected:
  // A 64×64 16-bit MR whose Pixel Data is resized to `bytes`.
  fs::path mrWithPixelData(const std::string& name, std::size_t bytes) {
    std::vector<std::int64_t> stored(64 * 64);
    for (std::size_t i = 0; i < stored.size(); ++i) stored[i] = static_cast<std::int64_t>((i * 37) % 4096);
    ScanImage im = imageOf(16, false, 1, stored, 64, 64, 1);
    im.header.modality = "MR";
    im.header.sopClassUid = "1.2.840.10008.5.1.4.1.1.4";
    original = im.values;
    const fs::path f = test::tempDir(std::string("len-") + name + GetParam().label) / "mr";
    DicomWriteOptions options;
    options.transferSyntaxUid = GetParam().uid;
    if (!writeScanImage(im, f, options).ok()) return {};
    const bool edited = test::editDataSet(f, [bytes](gdcm::DataSet& ds) {
      const gdcm::Tag tag(0x7FE0, 0x0010);
      gdcm::DataElement pd = ds.GetDataElement(tag);
      const gdcm::ByteValue* bv = pd.GetByteValue();
      std::vector<char> value(bv->GetPointer(), bv->GetPointer() + bv->GetLength());
      value.resize(bytes, '\0');
      pd.SetByteValue(value.data(), static_cast<std::uint32_t>(value.size()));
      ds.Replace(pd);
    });
    return edited ? f : fs::path();
  }
  std::vector<float> original;
};

TEST_P(PixelDataLength, TrailingPaddingIsAcceptedAndSaidAtDebugLevel) {
  const fs::path f = mrWithPixelData("pad", 8320);
  ASSERT_FALSE(f.empty());
  Result<ScanImage> im = makeError("not read");
  const auto lines = debugLines([&] { im = readScanImage(f); });
  ASSERT_TRUE(im.ok()) << im.message();
  EXPECT_EQ(im->header.transferSyntaxUid, GetParam().uid);
  EXPECT_EQ(im->values, original);
  bool said = false;
  for (const auto& l : lines) said = said || l.find("128 bytes beyond the 8192") != std::string::npos;
  EXPECT_TRUE(said) << "no debug line about the 128 extra bytes";
}

TEST_P(PixelDataLength, ShortfallIsRefused) {
  const fs::path f = mrWithPixelData("short", 8190);
  ASSERT_FALSE(f.empty());
  auto im = readScanImage(f);
  ASSERT_FALSE(im.ok());
  EXPECT_EQ(im.message(), f.string() +
                              ": Pixel Data is 8190 bytes, Rows×Columns×Frames×SamplesPerPixel×BitsAllocated "
                              "(64×64×1×1×16) needs 8192");
}

INSTANTIATE_TEST_SUITE_P(AllNative, PixelDataLength, ::testing::ValuesIn(kSyntaxes),
                         [](const ::testing::TestParamInfo<Syntax>& p) {
                           return std::string(p.param.label);
                         });

// An RT dose grid as the public corpus has it: 32-bit unsigned, multi-frame,
// values 795 000 .. 1 254 000 (0x00120160 = 1 180 000 among them).
class RtDose : public ::testing::TestWithParam<Syntax> {};

TEST_P(RtDose, DoseGridScalingGivesGy) {
  const std::vector<std::int64_t> stored = {795000,  1254000, 0x00120160, 1000000, 999999,  800001,
                                            1249000, 1031000, 803000,     798000,  1250000, 1027000};
  constexpr double kScaling = 1.0e-5;  // Gy per stored unit
  const ScanImage im = test::rtDoseGrid(stored, kScaling, 3, 2, 2);
  const fs::path f = test::tempDir(std::string("rtdose-") + GetParam().label) / "dose";
  DicomWriteOptions options;
  options.transferSyntaxUid = GetParam().uid;
  ASSERT_TRUE(writeScanImage(im, f, options).ok());
  EXPECT_EQ(fileTail(f, stored.size() * 4), encoded(stored, 32, GetParam().bigEndian));

  auto back = readScanImage(f);
  ASSERT_TRUE(back.ok()) << back.message();
  ASSERT_TRUE(back->header.doseGridScaling.has_value());
  EXPECT_EQ(*back->header.doseGridScaling, kScaling);
  ASSERT_EQ(back->values.size(), stored.size());
  for (std::size_t i = 0; i < stored.size(); ++i)
    EXPECT_FLOAT_EQ(back->values[i], static_cast<float>(stored[i] * kScaling)) << "sample " << i;
  const ValueStats s = computeStats(*back);
  EXPECT_NEAR(s.min, 7.95, 1e-6);
  EXPECT_NEAR(s.max, 12.54, 1e-6);
}

// One frame with a Grid Frame Offset Vector but no Number of Frames, as real single-frame
// dose grids have it (pydicom's rtdose_1frame.dcm, rtdose_expb_1frame.dcm): GDCM's image
// reader aborted the process on it; other readers read one frame.
TEST_P(RtDose, OneFrameWithFrameOffsetsAndNoNumberOfFramesIsRead) {
  const std::vector<std::int64_t> stored = {795000, 1254000, 1000000, 803000, 1250000, 1027000};
  constexpr double kScaling = 1.0e-6;
  const ScanImage im = test::rtDoseGrid(stored, kScaling, 3, 2, 1);
  const fs::path f = test::tempDir(std::string("rtdose-fip-") + GetParam().label) / "dose";
  DicomWriteOptions options;
  options.transferSyntaxUid = GetParam().uid;
  ASSERT_TRUE(writeScanImage(im, f, options).ok());
  ASSERT_TRUE(test::editDataSet(f, [](gdcm::DataSet& ds) {
    ASSERT_FALSE(ds.FindDataElement(gdcm::Tag(0x0028, 0x0008)));
    test::putElement(ds, 0x0028, 0x0009, "AT", test::u16s({0x3004, 0x000C}));
    test::putElement(ds, 0x3004, 0x000C, "DS", "0\\5\\10");
  }));

  auto back = readScanImage(f);
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(back->header.frames, 1u);
  ASSERT_EQ(back->values.size(), stored.size());
  for (std::size_t i = 0; i < stored.size(); ++i)
    EXPECT_FLOAT_EQ(back->values[i], static_cast<float>(stored[i] * kScaling)) << "sample " << i;
}

// Fewer than two frame offsets break the element's VM (2-n); GDCM's image reader aborted on it.
TEST(RtDoseHeader, OneFrameOffsetIsRefused) {
  const ScanImage im = test::rtDoseGrid({1, 2, 3, 4}, 1.0e-3, 2, 2, 1);
  const fs::path f = test::tempDir("rtdose-one-offset") / "dose";
  ASSERT_TRUE(writeScanImage(im, f).ok());
  ASSERT_TRUE(test::editDataSet(f, [](gdcm::DataSet& ds) {
    test::putElement(ds, 0x0028, 0x0008, "IS", "1");
    test::putElement(ds, 0x3004, 0x000C, "DS", "0");
  }));
  auto back = readScanImage(f);
  ASSERT_FALSE(back.ok());
  EXPECT_EQ(back.message(),
            f.string() +
                ": Grid Frame Offset Vector (3004,000c) has 1 numeric value(s), at least 2 are "
                "required (VM 2-n, PS3.3 C.8.8.3.2)");
}

INSTANTIATE_TEST_SUITE_P(AllNative, RtDose, ::testing::ValuesIn(kSyntaxes),
                         [](const ::testing::TestParamInfo<Syntax>& p) {
                           return std::string(p.param.label);
                         });

TEST(RtDoseHeader, NonPositiveScalingIsRefused) {
  ScanImage im = imageOf(32, false, 1, {1, 2, 3, 4}, 2, 2, 1);
  im.header.modality = "RTDOSE";
  im.header.doseGridScaling = 1.0;
  const fs::path f = test::tempDir("rtdose-bad") / "dose";
  ASSERT_TRUE(writeScanImage(im, f).ok());
  ASSERT_TRUE(
      test::editDataSet(f, [](gdcm::DataSet& ds) { test::putElement(ds, 0x3004, 0x000E, "DS", "-1"); }));
  auto back = readScanImage(f);
  ASSERT_FALSE(back.ok());
  EXPECT_EQ(back.message(), f.string() + ": Dose Grid Scaling (3004,000e) \"-1\" is not a positive number");
}

// A file without High Bit (0028,0102): GDCM reads it as 0, which made the
// decoder shift by a negative count (UB, found by tools/fuzz, corpus
// dicom/no_high_bit.dcm). The header's default, Bits Stored − 1, is used.
TEST(PixelEncoding, MissingHighBitMeansBitsStoredMinusOne) {
  const fs::path dir = test::tempDir("no-high-bit");
  const ScanImage original = test::syntheticSlice(16, 16, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 1);
  const fs::path f = dir / "no_high_bit.dcm";
  ASSERT_TRUE(writeScanImage(original, f).ok());
  ASSERT_TRUE(test::editDataSet(f, [](gdcm::DataSet& ds) { ds.Remove(gdcm::Tag(0x0028, 0x0102)); }));
  const auto read = readScanImage(f);
  ASSERT_TRUE(read.ok()) << read.message();
  EXPECT_EQ(read->header.highBit, original.header.bitsStored - 1);
  EXPECT_EQ(read->values, original.values);
}

}  // namespace
}  // namespace ts::scans
