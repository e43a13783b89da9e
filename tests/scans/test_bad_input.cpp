// Bad input never crashes and never yields a partial image: each case is an
// error naming the file and the reason; a folder with bad files still loads.
#include <gdcmReader.h>
#include <gdcmSequenceOfFragments.h>
#include <gdcmWriter.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <fstream>

#include "core/library_output.hpp"
#include "core/log.hpp"
#include "scan_test_support.hpp"
#include "scans/catalogue.hpp"
#include "scans/dicom_writer.hpp"
#include "scans/scan_image.hpp"
#include "scans/series_volume.hpp"

namespace ts::scans {
namespace {
namespace fs = std::filesystem;

// A good 64×64 CT-like file.
fs::path goodFile(const fs::path& dir, const std::string& name = "good") {
  ScanImage im = test::syntheticSlice(64, 64, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 1);
  const fs::path f = dir / name;
  EXPECT_TRUE(writeScanImage(im, f).ok());
  return f;
}

// Offset of the first occurrence of an explicit-VR LE element header.
std::size_t findElement(const std::vector<unsigned char>& b, std::uint16_t g, std::uint16_t e,
                        const char* vr) {
  for (std::size_t i = 132; i + 6 < b.size(); ++i)
    if (b[i] == (g & 0xFF) && b[i + 1] == (g >> 8) && b[i + 2] == (e & 0xFF) && b[i + 3] == (e >> 8) &&
        b[i + 4] == vr[0] && b[i + 5] == vr[1])
      return i;
  return std::string::npos;
}

void expectError(const fs::path& f, const std::string& reasonPart) {
  auto im = readScanImage(f);
  ASSERT_FALSE(im.ok()) << f;
  EXPECT_EQ(im.message().rfind(f.string() + ": ", 0), 0u)
      << "message does not start with the file: " << im.message();
  EXPECT_NE(im.message().find(reasonPart), std::string::npos) << im.message();
  auto h = readScanHeader(f);  // the header path must not crash either
  (void)h;
}

TEST(BadInput, ZeroByteFile) {
  const fs::path dir = test::tempDir("bad-zero");
  std::ofstream(dir / "empty").close();
  expectError(dir / "empty", "empty file");
}

TEST(BadInput, NotDicom) {
  const fs::path dir = test::tempDir("bad-text");
  std::ofstream(dir / "notes.txt") << "Patient notes, definitely not DICOM.\n";
  expectError(dir / "notes.txt", "not a DICOM file");
  std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n',
                                    0,    0,   0,   13,  'I',  'H',  'D',  'R'};
  test::writeBytes(dir / "image.png", png);
  expectError(dir / "image.png", "not a DICOM file");
}

TEST(BadInput, TruncatedInPixelData) {
  const fs::path dir = test::tempDir("bad-trunc");
  const auto bytes = test::readBytes(goodFile(dir));
  test::writeBytes(dir / "half",
                   std::vector<unsigned char>(
                       bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(bytes.size() - 1000)));
  expectError(dir / "half", "(7fe0,0010) declares 8192 bytes");
}

TEST(BadInput, TruncatedInHeader) {
  const fs::path dir = test::tempDir("bad-trunc-header");
  const auto bytes = test::readBytes(goodFile(dir));
  for (std::size_t cut : {3u, 100u, 131u, 135u, 200u, 400u}) {
    const fs::path f = dir / ("cut" + std::to_string(cut));
    test::writeBytes(
        f, std::vector<unsigned char>(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(cut)));
    auto im = readScanImage(f);
    EXPECT_FALSE(im.ok()) << cut;
    if (!im.ok()) {
      EXPECT_EQ(im.message().rfind(f.string() + ": ", 0), 0u) << im.message();
    }
  }
}

TEST(BadInput, DeclaredLengthBeyondEndOfFile) {
  const fs::path dir = test::tempDir("bad-length");
  auto bytes = test::readBytes(goodFile(dir));
  const std::size_t at = findElement(bytes, 0x0008, 0x103E, "LO");  // Series Description
  ASSERT_NE(at, std::string::npos);
  bytes[at + 6] = 0xF0;  // 16-bit length -> 65520
  bytes[at + 7] = 0xFF;
  test::writeBytes(dir / "length", bytes);
  expectError(dir / "length", "(0008,103e) declares 65520 bytes");
  // A huge 32-bit length on Pixel Data (OW): must not be allocated.
  auto px = test::readBytes(dir / "good");
  const std::size_t p = findElement(px, 0x7FE0, 0x0010, "OW");
  ASSERT_NE(p, std::string::npos);
  px[p + 8] = 0xF0;
  px[p + 9] = 0xFF;
  px[p + 10] = 0xFF;
  px[p + 11] = 0x7F;
  test::writeBytes(dir / "huge", px);
  expectError(dir / "huge", "declares 2147483632 bytes");
}

// A VR outside the standard's list: GDCM would read a 32-bit length from the
// value's first bytes and allocate it (found by tools/fuzz, corpus dicom/unknown_vr.dcm).
TEST(BadInput, UnknownVrIsRefusedBeforeGdcm) {
  const fs::path dir = test::tempDir("bad-vr");
  auto bytes = test::readBytes(goodFile(dir));
  const std::size_t at = findElement(bytes, 0x0008, 0x103E, "LO");  // Series Description
  ASSERT_NE(at, std::string::npos);
  bytes[at + 4] = 'T';
  bytes[at + 5] = 'I';
  test::writeBytes(dir / "vr", bytes);
  expectError(dir / "vr", "element (0008,103e) at byte " + std::to_string(at) + " has the unknown VR 'TI'");
}

// Found by fuzzing (corpus dicom/unknown_photometric.dcm): GDCM's raw codec asserts
// (gdcmRAWCodec.cxx:111) on a Photometric Interpretation it does not know.
TEST(BadInput, UnknownPhotometricInterpretationIsRefusedBeforeDecoding) {
  const fs::path dir = test::tempDir("bad-photometric");
  auto bytes = test::readBytes(goodFile(dir));
  const std::size_t at = findElement(bytes, 0x0028, 0x0004, "CS");
  ASSERT_NE(at, std::string::npos);
  ASSERT_EQ(std::string(bytes.begin() + at + 8, bytes.begin() + at + 19), "MONOCHROME2");
  bytes[at + 18] = '4';
  test::writeBytes(dir / "pi", bytes);
  expectError(dir / "pi",
              "Photometric Interpretation \"MONOCHROME4\" is not a defined term (PS3.3 C.7.6.3.1.2)");
}

// Found by fuzzing (corpus dicom/samples_per_pixel_129.dcm): GDCM's pixmap
// reader asserts on Samples per Pixel above 4 (gdcmPixelFormat.h:94), so the
// header is validated before GDCM reads the image.
TEST(BadInput, UnsupportedSamplesPerPixelIsRefusedBeforeGdcmReadsTheImage) {
  const fs::path dir = test::tempDir("bad-samples");
  auto bytes = test::readBytes(goodFile(dir));
  const std::size_t at = findElement(bytes, 0x0028, 0x0002, "US");
  ASSERT_NE(at, std::string::npos);
  bytes[at + 8] = 129;
  test::writeBytes(dir / "spp", bytes);
  for (const auto& message : {readScanImage(dir / "spp").message(), readScanHeader(dir / "spp").message()})
    EXPECT_EQ(message, (dir / "spp").string() + ": Samples per Pixel 129 is not supported (1 or 3)");
}

// Found by fuzzing (corpus dicom/rle_native_pixel_data.dcm): RLE Lossless
// named with native (not encapsulated) Pixel Data. The codec fails, and
// GDCM's ImageChangeTransferSyntax::Change() leaked the buffer it had
// allocated for the decoding (LeakSanitizer, 48 + 88 bytes); the reader
// decodes with Image::GetBuffer and refuses the file in one line. (The leak
// itself shows under ASan in fuzz_replay.dicom on the reproducer; this
// synthetic file is refused the same way but did not leak before.)
TEST(BadInput, EncapsulatedSyntaxWithNativePixelDataIsRefused) {
  const fs::path dir = test::tempDir("bad-rle-native");
  const fs::path f = goodFile(dir);
  // Shorter than the 8192 bytes of the image: GDCM takes Pixel Data of the
  // right length as native whatever the syntax, and keeps RLE for this one.
  ASSERT_TRUE(test::editDataSet(
      f, [](gdcm::DataSet& ds) { test::putElement(ds, 0x7FE0, 0x0010, "OW", std::string(4096, '\x01')); }));
  auto bytes = test::readBytes(f);
  const std::string explicitLe = "1.2.840.10008.1.2.1";
  const auto at = std::search(bytes.begin(), bytes.end(), explicitLe.begin(), explicitLe.end());
  ASSERT_NE(at, bytes.end());
  *(at + static_cast<std::ptrdiff_t>(explicitLe.size()) - 1) = '5';  // 1.2.840.10008.1.2.5, RLE Lossless
  test::writeBytes(dir / "rle", bytes);
  auto im = readScanImage(dir / "rle");
  ASSERT_FALSE(im.ok());
  EXPECT_EQ(im.message(),
            (dir / "rle").string() +
                ": cannot decode transfer syntax RLE Lossless (unsupported or corrupt compressed data)");
}

// Found by fuzzing (corpus dicom/intercept_without_slope.dcm): GDCM's image reader asserts
// on a Rescale Intercept without its Rescale Slope; the slope is 1, as the header takes it.
TEST(BadInput, RescaleInterceptWithoutSlopeReadsWithSlopeOne) {
  const fs::path dir = test::tempDir("intercept-only");
  const fs::path f = goodFile(dir);
  auto original = readScanImage(f);
  ASSERT_TRUE(original.ok()) << original.message();
  ASSERT_TRUE(test::editDataSet(f, [](gdcm::DataSet& ds) {
    ds.Remove(gdcm::Tag(0x0028, 0x1053));
    test::putElement(ds, 0x0028, 0x1052, "DS", "-1024");
    // An MR image: GDCM's MR path is the one that asserts.
    test::putElement(ds, 0x0008, 0x0016, "UI", std::string("1.2.840.10008.5.1.4.1.1.4") + '\0');
    test::putElement(ds, 0x0008, 0x0060, "CS", "MR");
  }));
  auto back = readScanImage(f);
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(back->header.rescaleSlope, 1.0);
  EXPECT_EQ(back->header.rescaleIntercept, -1024.0);
  ASSERT_EQ(back->values.size(), original->values.size());
  const double s0 = original->header.rescaleSlope, i0 = original->header.rescaleIntercept;
  for (std::size_t i = 0; i < back->values.size(); i += 97)  // the same stored values, slope 1
    EXPECT_FLOAT_EQ(back->values[i], static_cast<float>((original->values[i] - i0) / s0 - 1024.0))
        << "sample " << i;
}

// Found by fuzzing (corpus dicom/palette_without_tables.dcm): GDCM's lookup of the
// Photometric Interpretation takes a prefix ("PALETTE COL" is PALETTE COLOR), and its
// pixmap reader asserts on PALETTE COLOR without the lookup tables.
TEST(BadInput, PhotometricInterpretationIsAnExactDefinedTermAndAPaletteHasItsTables) {
  const fs::path dir = test::tempDir("bad-palette");
  const fs::path prefix = goodFile(dir, "prefix"), noTables = goodFile(dir, "no-tables");
  ASSERT_TRUE(test::editDataSet(
      prefix, [](gdcm::DataSet& ds) { test::putElement(ds, 0x0028, 0x0004, "CS", "PALETTE COL"); }));
  ASSERT_TRUE(test::editDataSet(
      noTables, [](gdcm::DataSet& ds) { test::putElement(ds, 0x0028, 0x0004, "CS", "PALETTE COLOR"); }));
  for (const auto& message : {readScanImage(prefix).message(), readScanHeader(prefix).message()})
    EXPECT_EQ(message,
              prefix.string() +
                  ": Photometric Interpretation \"PALETTE COL\" is not a defined term (PS3.3 C.7.6.3.1.2)");
  for (const auto& message : {readScanImage(noTables).message(), readScanHeader(noTables).message()})
    EXPECT_EQ(message,
              noTables.string() +
                  ": PALETTE COLOR without its R palette lookup table (descriptor (0028,1101) and data "
                  "(0028,1201) or (0028,1221), PS3.3 C.7.9)");
}

// Found by fuzzing (corpus dicom/ybr_full_42_one_sample.dcm): GDCM reads "YBR_FULL_42"
// (by prefix) as YBR_FULL_422, 3 samples per pixel whatever Samples per Pixel says, and
// its raw codec then read past the Pixel Data (ASan heap-buffer-overflow in
// RAWCodec::DecodeBytes). The term must be exact; the layout GDCM reads is also
// checked against the header before it decodes.
TEST(BadInput, PhotometricInterpretationImplyingOtherSamplesIsRefusedBeforeDecoding) {
  const fs::path dir = test::tempDir("bad-ybr-one-sample");
  const fs::path f = goodFile(dir);
  ASSERT_TRUE(test::editDataSet(
      f, [](gdcm::DataSet& ds) { test::putElement(ds, 0x0028, 0x0004, "CS", "YBR_FULL_42"); }));
  for (const auto& message : {readScanImage(f).message()})
    EXPECT_EQ(message,
              f.string() +
                  ": Photometric Interpretation \"YBR_FULL_42\" is not a defined term (PS3.3 C.7.6.3.1.2)");
}

// Found by fuzzing (corpus dicom/planar_configuration_128.dcm): GDCM asserts on a
// Planar Configuration other than 0 or 1 (gdcmBitmap.cxx:148); the header
// refuses values outside the enumerated ones first.
TEST(BadInput, PlanarConfigurationAndPixelRepresentationBeyondTheirValuesAreRefused) {
  const fs::path dir = test::tempDir("bad-enumerated");
  const fs::path planar = goodFile(dir, "planar");
  ASSERT_TRUE(test::editDataSet(
      planar, [](gdcm::DataSet& ds) { test::putElement(ds, 0x0028, 0x0006, "US", test::u16s({128})); }));
  const fs::path representation = goodFile(dir, "representation");
  ASSERT_TRUE(test::editDataSet(representation, [](gdcm::DataSet& ds) {
    test::putElement(ds, 0x0028, 0x0103, "US", test::u16s({2}));
  }));
  for (const auto& message : {readScanImage(planar).message(), readScanHeader(planar).message()})
    EXPECT_EQ(message, planar.string() + ": Planar Configuration 128 is not 0 or 1 (PS3.3 C.7.6.3.1.3)");
  for (const auto& message :
       {readScanImage(representation).message(), readScanHeader(representation).message()})
    EXPECT_EQ(message, representation.string() + ": Pixel Representation 2 is not 0 or 1 (PS3.3 C.7.6.3.1)");
}

// Found by fuzzing (corpus dicom/bits_stored_1_high_bit_7.dcm): GDCM's raw codec
// asserts on Bits Stored 1 with High Bit 7; PS3.5 8.1.1 fixes High Bit at
// Bits Stored - 1.
TEST(BadInput, HighBitOtherThanBitsStoredMinusOneIsRefused) {
  const fs::path dir = test::tempDir("bad-high-bit");
  const fs::path f = goodFile(dir);
  ASSERT_TRUE(test::editDataSet(
      f, [](gdcm::DataSet& ds) { test::putElement(ds, 0x0028, 0x0101, "US", test::u16s({1})); }));
  for (const auto& message : {readScanImage(f).message(), readScanHeader(f).message()})
    EXPECT_EQ(message, f.string() +
                           ": Bits Stored 1 / High Bit 15 inconsistent with Bits Allocated 16 (PS3.5 8.1.1: "
                           "High Bit is Bits Stored - 1)");
}

// Found by fuzzing (corpus dicom/high_bit_wrong_vr.dcm, iop_as_cs.dcm): GDCM
// asserts that an element it reads as a typed attribute has its dictionary VR
// (High Bit as SS, Image Orientation (Patient) as CS aborted it), so the
// pre-flight refuses any public element whose explicit VR does not fit PS3.6.
TEST(BadInput, ElementWithAnotherVrThanTheDictionarysIsRefusedBeforeGdcm) {
  const fs::path dir = test::tempDir("bad-vr");
  struct Case {
    std::uint16_t group, element;
    const char* tag;
    const char* vr;     // PS3.6's
    const char* other;  // same length field, another type
  };
  for (const Case& c :
       {Case{0x0028, 0x0102, "(0028,0102)", "US", "SS"}, Case{0x0020, 0x0037, "(0020,0037)", "DS", "CS"}}) {
    auto bytes = test::readBytes(goodFile(dir));
    const std::size_t at = findElement(bytes, c.group, c.element, c.vr);
    ASSERT_NE(at, std::string::npos);
    bytes[at + 4] = static_cast<unsigned char>(c.other[0]);
    bytes[at + 5] = static_cast<unsigned char>(c.other[1]);
    const fs::path f = dir / c.other;
    test::writeBytes(f, bytes);
    const std::string reason = std::string("element ") + c.tag + " at byte " + std::to_string(at) +
                               " has the VR '" + c.other + "', not " + c.vr + " (PS3.6; corrupt)";
    for (const auto& message : {readScanImage(f).message(), readScanHeader(f).message()})
      EXPECT_EQ(message, f.string() + ": " + reason);
  }
}

// PS3.5 7.1: elements ascend by tag, each at most once. GDCM assumes it (its
// pixmap reader aborts on some files that break it: corpus dicom/out_of_order.dcm),
// so the pre-flight refuses the first element that does not ascend.
TEST(BadInput, ElementsOutOfTagOrderAreRefusedBeforeGdcm) {
  const fs::path dir = test::tempDir("bad-order");
  const auto bytes = test::readBytes(goodFile(dir));
  // Rows (0028,0010) and Columns (0028,0011): US, 8-byte header + 2-byte value each.
  const std::size_t rows = findElement(bytes, 0x0028, 0x0010, "US");
  ASSERT_NE(rows, std::string::npos);
  ASSERT_EQ(findElement(bytes, 0x0028, 0x0011, "US"), rows + 10);
  const std::string rule = " (data elements must ascend by tag, each at most once: PS3.5 7.1)";

  const auto expectRefused = [](const fs::path& f, const std::string& reason) {
    const auto image = readScanImage(f);
    ASSERT_FALSE(image.ok()) << f;
    EXPECT_EQ(image.message(), f.string() + ": " + reason);
    const auto header = readScanHeader(f);
    ASSERT_FALSE(header.ok()) << f;
    EXPECT_EQ(header.message(), f.string() + ": " + reason);
  };

  auto swapped = bytes;
  std::rotate(swapped.begin() + static_cast<std::ptrdiff_t>(rows),
              swapped.begin() + static_cast<std::ptrdiff_t>(rows + 10),
              swapped.begin() + static_cast<std::ptrdiff_t>(rows + 20));
  test::writeBytes(dir / "swapped", swapped);
  expectRefused(dir / "swapped",
                "element (0028,0010) at byte " + std::to_string(rows + 10) + " follows (0028,0011)" + rule);

  auto repeated = bytes;
  repeated[rows + 12] = 0x10;  // Columns' element number 0x0011 -> 0x0010
  test::writeBytes(dir / "repeated", repeated);
  expectRefused(dir / "repeated",
                "element (0028,0010) at byte " + std::to_string(rows + 10) + " repeats" + rule);
}

TEST(BadInput, PixelDataSizeDoesNotMatchRowsColumns) {
  const fs::path dir = test::tempDir("bad-mismatch");
  const fs::path f = goodFile(dir);
  ASSERT_TRUE(test::editDataSet(
      f, [](gdcm::DataSet& ds) { test::putElement(ds, 0x0028, 0x0010, "US", test::u16s({65})); }));
  expectError(f, "Pixel Data is 8192 bytes");
  const fs::path g = goodFile(dir, "g2");
  ASSERT_TRUE(
      test::editDataSet(g, [](gdcm::DataSet& ds) { test::putElement(ds, 0x0028, 0x0008, "IS", "2"); }));
  expectError(g, "needs 16384");
}

TEST(BadInput, MissingPixelData) {
  const fs::path dir = test::tempDir("bad-nopixels");
  const fs::path f = goodFile(dir);
  ASSERT_TRUE(test::editDataSet(f, [](gdcm::DataSet& ds) { ds.Remove(gdcm::Tag(0x7FE0, 0x0010)); }));
  expectError(f, "no Pixel Data");
}

TEST(BadInput, NonImageObjects) {
  const fs::path dir = test::tempDir("bad-nonimage");
  struct Kind {
    const char* sopClass;
    const char* modality;
    const char* expect;
  };
  for (const Kind& k : {Kind{"1.2.840.10008.5.1.4.1.1.481.5", "RTPLAN", "RT Plan"},
                        Kind{"1.2.840.10008.5.1.4.1.1.481.3", "RTSTRUCT", "RT Structure Set"},
                        Kind{"1.2.840.10008.5.1.4.1.1.88.11", "SR", "Basic Text SR"},
                        Kind{"1.2.840.10008.5.1.4.1.1.9.1.1", "ECG", "12-lead ECG"}}) {
    const fs::path f = goodFile(dir, k.modality);
    ASSERT_TRUE(test::editDataSet(f, [&](gdcm::DataSet& ds) {
      ds.Remove(gdcm::Tag(0x7FE0, 0x0010));
      for (std::uint16_t e : {0x0002, 0x0004, 0x0010, 0x0011, 0x0100, 0x0101, 0x0102, 0x0103})
        ds.Remove(gdcm::Tag(0x0028, e));
      test::putElement(
          ds, 0x0008, 0x0016, "UI",
          std::string(k.sopClass) + (std::string(k.sopClass).size() % 2 ? std::string(1, '\0') : ""));
      test::putElement(ds, 0x0008, 0x0060, "CS", k.modality);
    }));
    expectError(f, "not an image");
    expectError(f, k.expect);
  }
}

// Found by fuzzing (corpus dicom/sop_class_with_newline.dcm): a file's own
// strings quoted in a refusal may hold control characters; they print as '?'
// so that the message stays one line.
TEST(BadInput, ControlCharactersOfTheFileAreQuotedAsQuestionMarks) {
  const fs::path dir = test::tempDir("bad-control-chars");
  const fs::path nonImage = goodFile(dir, "non_image");
  ASSERT_TRUE(test::editDataSet(nonImage, [](gdcm::DataSet& ds) {
    ds.Remove(gdcm::Tag(0x7FE0, 0x0010));
    for (std::uint16_t e : {0x0002, 0x0004, 0x0010, 0x0011, 0x0100, 0x0101, 0x0102, 0x0103})
      ds.Remove(gdcm::Tag(0x0028, e));
    test::putElement(ds, 0x0008, 0x0016, "UI", std::string("1.2.3\n4\0", 8));
    test::putElement(ds, 0x0008, 0x0060, "CS", "O\r\x1b ");
  }));
  for (const auto& message : {readScanImage(nonImage).message(), readScanHeader(nonImage).message()})
    EXPECT_EQ(message, nonImage.string() + ": not an image: no Pixel Data (1.2.3?4, modality O?\?)");

  const fs::path image = goodFile(dir, "image");
  ASSERT_TRUE(test::editDataSet(
      image, [](gdcm::DataSet& ds) { test::putElement(ds, 0x0028, 0x0004, "CS", "MONO\nCHROME2"); }));
  for (const auto& message : {readScanImage(image).message(), readScanHeader(image).message()})
    EXPECT_EQ(message,
              image.string() +
                  ": Photometric Interpretation \"MONO?CHROME2\" is not a defined term (PS3.3 C.7.6.3.1.2)");
}

TEST(BadInput, UnsupportedTransferSyntax) {
  const fs::path dir = test::tempDir("bad-syntax");
  const fs::path f = goodFile(dir);
  // Claim MPEG-2 with an encapsulated fragment of noise.
  {
    gdcm::Reader r;
    r.SetFileName(f.string().c_str());
    ASSERT_TRUE(r.Read());
    gdcm::File& file = r.GetFile();
    gdcm::SmartPointer<gdcm::SequenceOfFragments> frags = new gdcm::SequenceOfFragments;
    gdcm::Fragment frag;
    std::string noise(4096, '\x5a');
    frag.SetByteValue(noise.data(), static_cast<std::uint32_t>(noise.size()));
    frags->AddFragment(frag);
    gdcm::DataElement pd(gdcm::Tag(0x7FE0, 0x0010));
    pd.SetValue(*frags);
    pd.SetVLToUndefined();
    pd.SetVR(gdcm::VR::OB);
    file.GetDataSet().Replace(pd);
    file.GetHeader().SetDataSetTransferSyntax(gdcm::TransferSyntax::MPEG2MainProfile);
    file.GetHeader().Remove(gdcm::Tag(0x0002, 0x0010));
    gdcm::Writer w;
    w.SetFileName((dir / "mpeg2").string().c_str());
    w.SetFile(file);
    ASSERT_TRUE(w.Write());
  }
  expectError(dir / "mpeg2", "MPEG2");
}

TEST(BadInput, CorruptCompressedData) {
  const fs::path dir = test::tempDir("bad-jpegls");
  const fs::path f = goodFile(dir);
  ASSERT_EQ(test::reencode(f, dir / "jls", "1.2.840.10008.1.2.4.80"), "");
  auto bytes = test::readBytes(dir / "jls");
  // Overwrite the middle of the compressed stream with zeros.
  const std::size_t p = findElement(bytes, 0x7FE0, 0x0010, "OB");
  ASSERT_NE(p, std::string::npos);
  for (std::size_t i = p + 40; i < bytes.size() - 20; ++i) bytes[i] = 0;
  test::writeBytes(dir / "broken", bytes);
  auto im = readScanImage(dir / "broken");
  // Either refused with a reason, or (if the codec tolerated it) the full size: never a crash.
  if (!im.ok()) {
    EXPECT_EQ(im.message().rfind((dir / "broken").string() + ": ", 0), 0u) << im.message();
  } else {
    EXPECT_EQ(im->values.size(), 64u * 64u);
  }
}

TEST(BadInput, VolumeOver2GiBIsRefusedBeforeDecoding) {
  const fs::path dir = test::tempDir("bad-huge");
  std::vector<fs::path> files;
  for (int k = 0; k < 3; ++k) {
    const fs::path f = goodFile(dir, "s" + std::to_string(k));
    ASSERT_TRUE(test::editDataSet(f, [&](gdcm::DataSet& ds) {
      test::putElement(ds, 0x0028, 0x0010, "US", test::u16s({16384}));
      test::putElement(ds, 0x0028, 0x0011, "US", test::u16s({16384}));
      test::putElement(ds, 0x0020, 0x0032, "DS", "0\\0\\" + std::to_string(k));
    }));
    files.push_back(f);
  }
  auto v = loadSeriesVolume(files);
  ASSERT_FALSE(v.ok());
  EXPECT_NE(v.message().find("2 GiB"), std::string::npos) << v.message();
  // One 16384² slice of float is 1 GiB: fine by size, but its Pixel Data does not match.
  expectError(files[0], "Pixel Data is 8192 bytes");
}

TEST(BadInput, FolderWithBadFilesStillLoadsTheGoodSeries) {
  const fs::path dir = test::tempDir("bad-folder");
  std::vector<fs::path> good;
  for (int k = 0; k < 4; ++k) {
    ScanImage im = test::syntheticSlice(16, 16, {0, 0, 2.0 * k}, {1, 0, 0}, {0, 1, 0}, k + 1);
    good.push_back(dir / "series" / ("IM" + std::to_string(k)));
    fs::create_directories(good.back().parent_path());
    ASSERT_TRUE(writeScanImage(im, good.back()).ok());
  }
  std::ofstream(dir / "empty").close();
  std::ofstream(dir / "readme.txt") << "hello";
  auto bytes = test::readBytes(good[0]);
  test::writeBytes(dir / "truncated", std::vector<unsigned char>(bytes.begin(), bytes.begin() + 300));
  std::vector<std::string> logged;
  ts::log::setSink([&](ts::log::Level, std::string_view m) { logged.emplace_back(m); });
  auto cat = scanFolder(dir);
  ts::log::setSink(nullptr);
  ASSERT_TRUE(cat.ok()) << cat.message();
  ASSERT_EQ(cat->errors.size(), 3u);
  for (const auto& e : cat->errors) {
    EXPECT_FALSE(e.reason.empty());
    EXPECT_TRUE(fs::exists(e.file));
  }
  const auto ct = cat->entries(Category::Ct);
  ASSERT_EQ(ct.size(), 1u);
  EXPECT_EQ(ct[0]->imageCount, 4u);
  auto v = loadSeriesVolume(ct[0]->files);
  ASSERT_TRUE(v.ok()) << v.message();
  EXPECT_EQ(v->slices, 4u);
  // Patient identifiers never reach the log.
  for (const auto& m : logged) {
    EXPECT_EQ(m.find("PHANTOM^TOOLSIGHT"), std::string::npos) << m;
    EXPECT_EQ(m.find("TS-PHANTOM"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace ts::scans

namespace ts::scans {
namespace {

// libjpeg and OpenJPEG print their own messages to stderr from inside GDCM's codecs,
// past every logging API; they reach the debug log, and stderr stays clean (the one
// `error:` line is the caller's).
TEST(BadInput, CodecMessagesGoToTheDebugLogNotToStderr) {
  if (!LibraryOutputToLog::kCaptures) GTEST_SKIP() << "ASan build: scopes capture nothing";
  const fs::path dir = test::tempDir("codec-output");
  const fs::path good = goodFile(dir);
  std::vector<std::string> debugLines;
  ts::log::setSink([&](ts::log::Level l, std::string_view m) {
    if (l == ts::log::Level::Debug) debugLines.emplace_back(m);
  });
  for (const char* uid : {"1.2.840.10008.1.2.4.70", "1.2.840.10008.1.2.4.90"}) {
    const fs::path enc = dir / (std::string("enc-") + uid);
    ASSERT_EQ(test::reencode(good, enc, uid), "");
    // A byte pattern over the codestream's first header (JPEG: after SOI; JPEG 2000: SIZ).
    auto junk = test::readBytes(enc);
    const std::array<unsigned char, 2> soi{0xFF, 0xD8}, soc{0xFF, 0x4F};
    const auto& start = std::string(uid).ends_with(".90") ? soc : soi;
    const auto at = std::search(junk.begin(), junk.end(), start.begin(), start.end());
    ASSERT_NE(at, junk.end()) << uid;
    const auto from = static_cast<std::size_t>(at - junk.begin()) + 6;
    for (std::size_t i = from; i < std::min(junk.size(), from + 40); ++i)
      junk[i] = static_cast<unsigned char>(i * 37);
    const fs::path bad = dir / (std::string("junk-") + uid);
    test::writeBytes(bad, junk);
    ::testing::internal::CaptureStderr();
    (void)readScanImage(bad);
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << uid;
  }
  ts::log::setSink(nullptr);
  EXPECT_FALSE(debugLines.empty()) << "the codecs printed nothing: the test shows nothing";
}

// Compressed streams cut short or overwritten: refused with a reason (or,
// where a codec tolerates it, decoded to the full size), never a crash.
TEST(BadInput, CorruptAndTruncatedCompressedFiles) {
  const fs::path dir = test::tempDir("bad-compressed");
  const fs::path good = goodFile(dir);
  for (const char* uid : {"1.2.840.10008.1.2.1.99", "1.2.840.10008.1.2.5", "1.2.840.10008.1.2.4.70",
                          "1.2.840.10008.1.2.4.90"}) {
    const fs::path enc = dir / (std::string("enc-") + uid);
    ASSERT_EQ(test::reencode(good, enc, uid), "");
    const auto bytes = test::readBytes(enc);
    ASSERT_GT(bytes.size(), 400u);
    // Cut at 70 %.
    const fs::path cut = dir / (std::string("cut-") + uid);
    test::writeBytes(
        cut, std::vector<unsigned char>(bytes.begin(),
                                        bytes.begin() + static_cast<std::ptrdiff_t>(bytes.size() * 7 / 10)));
    auto a = readScanImage(cut);
    EXPECT_FALSE(a.ok()) << uid << " truncated file was accepted";
    if (!a.ok()) {
      EXPECT_EQ(a.message().rfind(cut.string() + ": ", 0), 0u) << a.message();
    }
    (void)readScanHeader(cut);
    // Overwrite the last 60 % with a byte pattern.
    auto junk = bytes;
    for (std::size_t i = junk.size() * 4 / 10; i < junk.size(); ++i)
      junk[i] = static_cast<unsigned char>(i * 37);
    const fs::path bad = dir / (std::string("junk-") + uid);
    test::writeBytes(bad, junk);
    auto b = readScanImage(bad);
    if (!b.ok()) {
      EXPECT_EQ(b.message().rfind(bad.string() + ": ", 0), 0u) << b.message();
    } else {
      EXPECT_EQ(b->values.size(), 64u * 64u) << uid;
    }
    (void)readScanHeader(bad);
  }
}

TEST(BadInput, HugeFrameCountIsRefusedBeforeAllocating) {
  const fs::path dir = test::tempDir("bad-frames");
  const fs::path f = goodFile(dir);
  ASSERT_TRUE(
      test::editDataSet(f, [](gdcm::DataSet& ds) { test::putElement(ds, 0x0028, 0x0008, "IS", "900000"); }));
  expectError(f, "2 GiB");
}

}  // namespace
}  // namespace ts::scans
