// Photometric interpretations, bit depths, rescale, windows, padding.
#include <gdcmSequenceOfItems.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scan_test_support.hpp"
#include "scans/dicom_writer.hpp"
#include "scans/display.hpp"
#include "scans/scan_image.hpp"

namespace ts::scans {
namespace {
namespace fs = std::filesystem;

ScanImage greyImage(unsigned bitsAllocated, unsigned bitsStored, bool isSigned,
                    const std::vector<float>& values, unsigned columns) {
  ScanImage im = test::syntheticSlice(columns, static_cast<unsigned>(values.size()) / columns, {0, 0, 0},
                                      {1, 0, 0}, {0, 1, 0}, 1);
  im.header.bitsAllocated = bitsAllocated;
  im.header.bitsStored = bitsStored;
  im.header.highBit = bitsStored - 1;
  im.header.pixelSigned = isSigned;
  im.header.modality = "OT";
  im.header.sopClassUid = "1.2.840.10008.5.1.4.1.1.7";  // Secondary Capture
  im.values = values;
  return im;
}

Result<ScanImage> roundTrip(const ScanImage& im, const std::string& name) {
  const fs::path f = test::tempDir(name) / "image";
  if (auto st = writeScanImage(im, f); !st) return st.error();
  return readScanImage(f);
}

struct DepthCase {
  unsigned allocated, stored;
  bool isSigned;
  std::vector<float> values;
};

TEST(PixelFormats, BitDepthsSignedAndUnsigned) {
  const std::vector<DepthCase> cases = {
      {8, 8, false, {0, 1, 127, 128, 200, 255}},
      {8, 8, true, {-128, -1, 0, 1, 100, 127}},
      {16, 16, false, {0, 1, 1000, 32768, 50000, 65535}},
      {16, 16, true, {-32768, -1024, -1, 0, 3071, 32767}},
      {16, 12, true, {-2048, -1000, -1, 0, 1, 2047}},
      {32, 32, false, {0, 1, 70000, 1.0e6f, 3.0e9f, 4294967040.0f}},  // float-exact values
      {32, 32, true, {-2147483648.0f, -70000, -1, 0, 70000, 2.0e9f}},
  };
  for (const auto& c : cases) {
    const std::string name =
        "depth" + std::to_string(c.allocated) + "-" + std::to_string(c.stored) + (c.isSigned ? "s" : "u");
    auto back = roundTrip(greyImage(c.allocated, c.stored, c.isSigned, c.values, 3), name);
    ASSERT_TRUE(back.ok()) << name << ": " << back.message();
    EXPECT_EQ(back->header.bitsAllocated, c.allocated) << name;
    EXPECT_EQ(back->header.pixelSigned, c.isSigned) << name;
    EXPECT_EQ(back->values, c.values) << name;
  }
}

TEST(PixelFormats, RescaleGivesModalityValues) {
  ScanImage im = greyImage(16, 16, false, {0, 1, 2, 400, 1000, 4000}, 3);
  im.header.rescaleSlope = 2.5;
  im.header.rescaleIntercept = -100.0;
  // values are modality values; the writer stores (v - b) / m.
  for (float& v : im.values) v = static_cast<float>(v * 2.5 - 100.0);
  auto back = roundTrip(im, "rescale");
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(back->header.rescaleSlope, 2.5);
  EXPECT_EQ(back->header.rescaleIntercept, -100.0);
  EXPECT_EQ(back->values, (std::vector<float>{-100, -97.5, -95, 900, 2400, 9900}));
  const ValueStats s = computeStats(*back);
  EXPECT_EQ(s.min, -100.0);
  EXPECT_EQ(s.max, 9900.0);
}

TEST(PixelFormats, BitsStoredMasksHighBitsAndSignExtends) {
  ScanImage u = greyImage(16, 16, false, {0xF123, 0x0FFF, 0x8001, 0x1000}, 2);
  const fs::path f = test::tempDir("mask") / "image";
  ASSERT_TRUE(writeScanImage(u, f).ok());
  ASSERT_TRUE(test::editDataSet(f, [](gdcm::DataSet& ds) {
    test::putElement(ds, 0x0028, 0x0101, "US", test::u16s({12}));
    test::putElement(ds, 0x0028, 0x0102, "US", test::u16s({11}));
  }));
  auto back = readScanImage(f);
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(back->values, (std::vector<float>{0x123, 0xFFF, 0x001, 0x000}));
  ASSERT_TRUE(test::editDataSet(
      f, [](gdcm::DataSet& ds) { test::putElement(ds, 0x0028, 0x0103, "US", test::u16s({1})); }));
  back = readScanImage(f);
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(back->values, (std::vector<float>{0x123, -1, 1, 0}));
}

TEST(PixelFormats, OneBitImage) {
  ScanImage im = greyImage(8, 8, false, std::vector<float>(16, 0.0f), 8);
  const fs::path f = test::tempDir("onebit") / "image";
  ASSERT_TRUE(writeScanImage(im, f).ok());
  // 8×2 pixels, LSB first: 0b10110001, 0b00001111.
  ASSERT_TRUE(test::editDataSet(f, [](gdcm::DataSet& ds) {
    test::putElement(ds, 0x0028, 0x0100, "US", test::u16s({1}));
    test::putElement(ds, 0x0028, 0x0101, "US", test::u16s({1}));
    test::putElement(ds, 0x0028, 0x0102, "US", test::u16s({0}));
    test::putElement(ds, 0x7FE0, 0x0010, "OB", std::string{static_cast<char>(0xB1), static_cast<char>(0x0F)});
  }));
  auto back = readScanImage(f);
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(back->values, (std::vector<float>{1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 1, 0, 0, 0, 0}));
}

TEST(PixelFormats, Monochrome1IsInvertedForDisplay) {
  ScanImage im = greyImage(16, 12, false, {0, 1000, 2000, 4095}, 2);
  im.header.photometric = "MONOCHROME1";
  auto back = roundTrip(im, "mono1");
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_TRUE(back->header.invertedForDisplay());
  EXPECT_EQ(back->values, im.values);  // values are not inverted, display is
  auto shown = renderFrame(*back, 0);  // default window: min..max
  ASSERT_TRUE(shown.ok());
  EXPECT_EQ(shown->pixels[0], 255);  // lowest value displays white
  EXPECT_EQ(shown->pixels[3], 0);    // highest displays black
  EXPECT_GT(shown->pixels[1], shown->pixels[2]);
  im.header.photometric = "MONOCHROME2";
  auto plain = roundTrip(im, "mono2");
  ASSERT_TRUE(plain.ok());
  auto shown2 = renderFrame(*plain, 0);
  ASSERT_TRUE(shown2.ok());
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(shown2->pixels[i], 255 - shown->pixels[i]);
}

TEST(PixelFormats, WindowFirstPairAndLinearFunction) {
  auto ct = readScanImage(test::phantomDir() / "CT" / "CT0030");
  ASSERT_TRUE(ct.ok()) << ct.message();
  ASSERT_TRUE(ct->header.window.has_value());
  EXPECT_EQ(ct->header.window->centre, 40.0);  // file has 40\400 and 400\1800
  EXPECT_EQ(ct->header.window->width, 400.0);
  // PS3.3 C.11.2.1.2.1 for c=40, w=400: <= -160.5 -> 0, > 238.5 -> 255.
  const Window w{40, 400};
  EXPECT_EQ(applyWindow(-160.5, w), 0);
  EXPECT_EQ(applyWindow(-1000, w), 0);
  EXPECT_EQ(applyWindow(238.6, w), 255);
  EXPECT_EQ(applyWindow(39.5, w), 128);
}

TEST(PixelFormats, PaddingExcludedFromStatsAndBlack) {
  ScanImage im = greyImage(16, 16, true, {-2000, -1000, 0, 500}, 2);
  im.header.paddingValue = -2000;
  im.padding = {1, 0, 0, 0};
  auto back = roundTrip(im, "padding");
  ASSERT_TRUE(back.ok()) << back.message();
  ASSERT_EQ(back->padding, (std::vector<std::uint8_t>{1, 0, 0, 0}));
  const ValueStats s = computeStats(*back);
  EXPECT_EQ(s.min, -1000.0);
  EXPECT_EQ(s.count, 3u);
  auto shown = renderFrame(*back, 0, Window{-3000, 10});  // everything above the window...
  ASSERT_TRUE(shown.ok());
  EXPECT_EQ(shown->pixels[0], 0);  // ...except padding, which stays black
  EXPECT_EQ(shown->pixels[1], 255);
}

TEST(PixelFormats, MultiFrame) {
  ScanImage im = greyImage(16, 16, false, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}, 2);
  im.header.rows = 2;
  im.header.frames = 3;
  im.header.geometry.hasPosition = im.header.geometry.hasOrientation = false;
  auto back = roundTrip(im, "multiframe");
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(back->header.frames, 3u);
  EXPECT_EQ(back->values, im.values);
  auto f2 = renderFrame(*back, 2, Window{10.5, 3});
  ASSERT_TRUE(f2.ok());
  EXPECT_EQ(f2->pixels[0], 0);    // 9
  EXPECT_EQ(f2->pixels[3], 255);  // 12
  EXPECT_FALSE(renderFrame(*back, 3).ok());
}

ScanImage rgbImage() {
  ScanImage im = greyImage(8, 8, false, std::vector<float>(2 * 2 * 3), 2);
  im.header.rows = 2;
  im.header.samplesPerPixel = 3;
  im.header.photometric = "RGB";
  im.samples = 3;
  im.values = {255, 0, 0, 0, 255, 0, 0, 0, 255, 200, 100, 50};
  return im;
}

TEST(PixelFormats, Rgb) {
  auto back = roundTrip(rgbImage(), "rgb");
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(back->samples, 3u);
  EXPECT_EQ(back->values, rgbImage().values);
  auto shown = renderFrame(*back, 0);
  ASSERT_TRUE(shown.ok());
  EXPECT_EQ(shown->channels, 3u);
  EXPECT_EQ(shown->pixels[9], 200);
}

TEST(PixelFormats, RgbPlanarConfiguration1) {
  const ScanImage rgb = rgbImage();
  const fs::path f = test::tempDir("planar") / "image";
  ASSERT_TRUE(writeScanImage(rgb, f).ok());
  std::string planes;
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t p = 0; p < 4; ++p)
      planes.push_back(static_cast<char>(static_cast<unsigned char>(rgb.values[3 * p + c])));
  ASSERT_TRUE(test::editDataSet(f, [&](gdcm::DataSet& ds) {
    test::putElement(ds, 0x0028, 0x0006, "US", test::u16s({1}));
    test::putElement(ds, 0x7FE0, 0x0010, "OB", planes);
  }));
  auto back = readScanImage(f);
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(back->values, rgb.values);
}

// GDCM 3.0's (experimental) lossy JPEG encoder converts colour to YCbCr
// inside the stream but leaves Photometric Interpretation RGB (dcmtk's
// dcmdjpeg decodes such a file to YCbCr too). Label the file with what the
// stream holds, YBR_FULL_422, as a conformant encoder would; reading it
// back must then give RGB close to the original.
TEST(PixelFormats, JpegBaselineColourReadsBackAsRgb) {
  ScanImage im = rgbImage();
  im.header.rows = im.header.columns = 32;
  im.values.resize(32 * 32 * 3);
  for (unsigned j = 0; j < 32; ++j)
    for (unsigned i = 0; i < 32; ++i) {
      float* px = &im.values[(j * 32 + i) * 3];
      px[0] = static_cast<float>(40 + 6 * i);
      px[1] = static_cast<float>(200 - 4 * j);
      px[2] = 90.0f;
    }
  const fs::path dir = test::tempDir("jpegrgb");
  ASSERT_TRUE(writeScanImage(im, dir / "rgb").ok());
  ASSERT_EQ(test::reencode(dir / "rgb", dir / "jpeg", "1.2.840.10008.1.2.4.50"), "");
  ASSERT_TRUE(test::editDataSet(
      dir / "jpeg", [](gdcm::DataSet& ds) { test::putElement(ds, 0x0028, 0x0004, "CS", "YBR_FULL_422"); }));
  auto back = readScanImage(dir / "jpeg");
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(back->header.transferSyntaxUid, "1.2.840.10008.1.2.4.50");
  ASSERT_EQ(back->samples, 3u);
  double worst = 0.0;
  for (std::size_t i = 0; i < im.values.size(); ++i)
    worst = std::max(worst, std::abs(double{back->values[i]} - im.values[i]));
  EXPECT_LE(worst, 16.0) << "photometric in file: " << back->header.photometric;
}

TEST(PixelFormats, YbrFullIsConvertedToRgb) {
  const ScanImage rgb = rgbImage();
  const fs::path f = test::tempDir("ybr") / "image";
  ASSERT_TRUE(writeScanImage(rgb, f).ok());
  std::string ybr;
  for (std::size_t p = 0; p < 4; ++p) {
    const double r = rgb.values[3 * p], g = rgb.values[3 * p + 1], b = rgb.values[3 * p + 2];
    const double y = 0.299 * r + 0.587 * g + 0.114 * b;
    const double cb = -0.168736 * r - 0.331264 * g + 0.5 * b + 128.0;
    const double cr = 0.5 * r - 0.418688 * g - 0.081312 * b + 128.0;
    for (double v : {y, cb, cr})
      ybr.push_back(static_cast<char>(static_cast<unsigned char>(std::clamp(std::lround(v), 0L, 255L))));
  }
  ASSERT_TRUE(test::editDataSet(f, [&](gdcm::DataSet& ds) {
    test::putElement(ds, 0x0028, 0x0004, "CS", "YBR_FULL");
    test::putElement(ds, 0x7FE0, 0x0010, "OB", ybr);
  }));
  auto back = readScanImage(f);
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(back->header.photometric, "YBR_FULL");
  ASSERT_EQ(back->values.size(), rgb.values.size());
  for (std::size_t i = 0; i < rgb.values.size(); ++i) EXPECT_NEAR(back->values[i], rgb.values[i], 2.0) << i;
}

TEST(PixelFormats, PaletteColour) {
  ScanImage im = greyImage(8, 8, false, {0, 64, 128, 255}, 2);
  const fs::path f = test::tempDir("palette") / "image";
  ASSERT_TRUE(writeScanImage(im, f).ok());
  std::string red, green, blue;
  for (unsigned i = 0; i < 256; ++i) {
    red += test::u16s({i * 257});
    green += test::u16s({(255 - i) * 257});
    blue += test::u16s({0x8080});
  }
  ASSERT_TRUE(test::editDataSet(f, [&](gdcm::DataSet& ds) {
    test::putElement(ds, 0x0028, 0x0004, "CS", "PALETTE COLOR");
    for (std::uint16_t e : {0x1101, 0x1102, 0x1103})
      test::putElement(ds, 0x0028, e, "US", test::u16s({256, 0, 16}));
    test::putElement(ds, 0x0028, 0x1201, "OW", red);
    test::putElement(ds, 0x0028, 0x1202, "OW", green);
    test::putElement(ds, 0x0028, 0x1203, "OW", blue);
  }));
  auto back = readScanImage(f);
  ASSERT_TRUE(back.ok()) << back.message();
  ASSERT_EQ(back->samples, 3u);
  auto shown = renderFrame(*back, 0);
  ASSERT_TRUE(shown.ok());
  // index 0 -> (0, 255, 128), 128 -> (128, 127, 128), 255 -> (255, 0, 128)
  EXPECT_EQ(shown->pixels[0], 0);
  EXPECT_EQ(shown->pixels[1], 255);
  EXPECT_EQ(shown->pixels[2], 128);
  EXPECT_EQ(shown->pixels[6], 128);
  EXPECT_EQ(shown->pixels[7], 127);
  EXPECT_EQ(shown->pixels[9], 255);
  EXPECT_EQ(shown->pixels[10], 0);
}

TEST(PixelFormats, VoiLutWhenNoWindow) {
  ScanImage im = greyImage(16, 16, false, {0, 100, 399, 1000}, 2);
  const fs::path f = test::tempDir("voilut") / "image";
  ASSERT_TRUE(writeScanImage(im, f).ok());
  std::string data;
  for (unsigned i = 0; i < 400; ++i) data += test::u16s({i * 255 / 399});
  ASSERT_TRUE(test::editDataSet(f, [&](gdcm::DataSet& ds) {
    gdcm::Item item;
    item.SetVLToUndefined();
    gdcm::DataSet& nested = item.GetNestedDataSet();
    test::putElement(nested, 0x0028, 0x3002, "US", test::u16s({400, 0, 8}));
    test::putElement(nested, 0x0028, 0x3006, "OW", data);
    gdcm::SmartPointer<gdcm::SequenceOfItems> sq = new gdcm::SequenceOfItems;
    sq->SetLengthToUndefined();
    sq->AddItem(item);
    gdcm::DataElement de(gdcm::Tag(0x0028, 0x3010));
    de.SetVR(gdcm::VR::SQ);
    de.SetValue(*sq);
    de.SetVLToUndefined();
    ds.Replace(de);
  }));
  auto back = readScanImage(f);
  ASSERT_TRUE(back.ok()) << back.message();
  ASSERT_FALSE(back->header.window.has_value());
  ASSERT_TRUE(back->header.voiLut.has_value());
  EXPECT_EQ(back->header.voiLut->data.size(), 400u);
  auto shown = renderFrame(*back, 0);
  ASSERT_TRUE(shown.ok());
  EXPECT_EQ(shown->pixels[0], 0);
  EXPECT_EQ(shown->pixels[1], 100 * 255 / 399);
  EXPECT_EQ(shown->pixels[2], 255);
  EXPECT_EQ(shown->pixels[3], 255);  // beyond the LUT: last entry
}

// --window C,W of scan export and scan view: exactly two finite numbers, width >= 1.
TEST(ParseWindow, TwoFiniteNumbersWidthAtLeastOne) {
  const auto w = parseWindow("40,400");
  ASSERT_TRUE(w.ok());
  EXPECT_EQ(w->centre, 40.0);
  EXPECT_EQ(w->width, 400.0);
  const auto v = parseWindow("-1e3,1");
  ASSERT_TRUE(v.ok());
  EXPECT_EQ(v->centre, -1000.0);
  EXPECT_EQ(v->width, 1.0);
  for (const char* bad : {"nan,400", "40,inf", "40,400,3", "40,0.5", "40", ",400", "40,", "40;400", ""}) {
    const auto r = parseWindow(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.message(),
              std::string("expected CENTRE,WIDTH, two finite numbers with WIDTH >= 1 (got ") + bad + ")");
  }
}

}  // namespace
}  // namespace ts::scans
