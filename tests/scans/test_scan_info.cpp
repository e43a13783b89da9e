// What `scan info` reports, in-process: the exact keys and values of
// imageInfo, seriesInfo and catalogueInfo on written test files and on the
// phantom, and the text listings made from given JSON. The expected values
// come from how the files were written (pixel value formula, geometry), not
// from the code under test.
#include <gtest/gtest.h>

#include "scan_test_support.hpp"
#include "scans/catalogue.hpp"
#include "scans/dicom_writer.hpp"
#include "scans/phantom.hpp"
#include "scans/scan_info.hpp"

namespace ts::scans {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> keysOf(const InfoJson& j) {
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  return keys;
}

// syntheticSlice's values: v(i, j) = 7 i + 13 j + 100 instance - 1000. On a
// 4×3 slice: min = 100 instance - 1000, max = min + 7·3 + 13·2 = min + 47,
// mean = min + 7·1.5 + 13·1 = min + 23.5.
constexpr unsigned kColumns = 4;
constexpr unsigned kRows = 3;
double sliceMin(int instance) { return 100.0 * instance - 1000.0; }

// Three axial slices of one series, 1 mm apart, at z = 0, 1, 2; the file of
// `brokenInstance` (1-based, 0 = none) declares more rows than its Pixel Data holds.
std::vector<fs::path> writeSeries(const fs::path& dir, int brokenInstance = 0) {
  std::vector<fs::path> files;
  for (int instance = 1; instance <= 3; ++instance) {
    ScanImage im =
        test::syntheticSlice(kColumns, kRows, {-5.0, 10.0, instance - 1.0}, {1, 0, 0}, {0, 1, 0}, instance);
    const fs::path f = dir / ("IM" + std::to_string(instance));
    EXPECT_TRUE(writeScanImage(im, f).ok());
    if (instance == brokenInstance) {
      EXPECT_TRUE(test::editDataSet(
          f, [](gdcm::DataSet& ds) { test::putElement(ds, 0x0028, 0x0010, "US", test::u16s({kRows + 2})); }));
    }
    files.push_back(f);
  }
  return files;
}

// The catalogue's fields of writeSeries' series, which seriesInfo lists
// first, followed by `more`.
InfoJson writtenSeriesAnd(const InfoJson& more) {
  InfoJson j = {{"series_instance_uid", "1.2.3.4.1"}, {"modality", "CT"},   {"category", "CT"},
                {"description", "synthetic"},         {"date", "20260101"}, {"images", 3}};
  for (const auto& [key, value] : more.items()) j[key] = value;
  return j;
}

TEST(ScanInfo, ImageInfoHasEveryKeyInOrderWithTheFilesValues) {
  const fs::path dir = test::tempDir("info-image");
  ScanImage im = test::syntheticSlice(kColumns, kRows, {-5.0, 10.0, 2.5}, {1, 0, 0}, {0, 1, 0}, 1);
  im.header.window = Window{40.0, 400.0};
  ASSERT_TRUE(writeScanImage(im, dir / "IM1").ok());
  auto back = readScanImage(dir / "IM1");
  ASSERT_TRUE(back.ok()) << back.message();
  const InfoJson j = imageInfo(*back);
  const InfoJson expected = {
      {"file", (dir / "IM1").string()},
      {"modality", "CT"},
      {"rows", 3},
      {"columns", 4},
      {"frames", 1},
      {"photometric", "MONOCHROME2"},
      {"transfer_syntax", "1.2.840.10008.1.2.1"},
      {"transfer_syntax_name", "Explicit VR Little Endian"},
      {"samples_per_pixel", 1},
      {"bits_allocated", 16},
      {"bits_stored", 16},
      {"signed", true},
      {"rescale", {1.0, 0.0}},
      {"window", {40.0, 400.0}},
      {"window_source", "file"},
      {"min", -900.0},
      {"max", -853.0},
      {"mean", -876.5},
      {"sop_instance_uid", "1.2.3.4.1.1"},
      {"series_instance_uid", "1.2.3.4.1"},
      {"study_instance_uid", "1.2.3.4"},
      {"series_description", "synthetic"},
      {"date", "20260101"},
      {"pixel_spacing", {0.8, 0.7}},
      {"position", {-5.0, 10.0, 2.5}},
      {"orientation", {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}}},
  };
  EXPECT_EQ(keysOf(j), keysOf(expected));
  EXPECT_EQ(j, expected) << j.dump(2);
}

// No window in the file: centre (min + max) / 2, width max - min + 1
// (docs/SCANS.md); a Pixel Padding Value is reported and its pixels excluded.
TEST(ScanInfo, ImageInfoWindowFromMinMaxAndPadding) {
  const fs::path dir = test::tempDir("info-padding");
  ScanImage im = test::syntheticSlice(kColumns, kRows, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 1);
  im.header.paddingValue = -900.0;  // pixel (0, 0) only
  im.padding.assign(im.values.size(), 0);
  im.padding[0] = 1;
  ASSERT_TRUE(writeScanImage(im, dir / "IM1").ok());
  auto back = readScanImage(dir / "IM1");
  ASSERT_TRUE(back.ok()) << back.message();
  const InfoJson j = imageInfo(*back);
  EXPECT_EQ(j["window_source"], "min_max");
  EXPECT_EQ(j["min"], -893.0);  // pixel (1, 0): -900 + 7
  EXPECT_EQ(j["max"], -853.0);
  EXPECT_EQ(j["window"], InfoJson::array({(-893.0 - 853.0) / 2.0, -853.0 + 893.0 + 1.0}));
  EXPECT_EQ(j["pixel_padding_value"], -900.0);
  EXPECT_EQ(keysOf(j).back(), "pixel_padding_value");
}

TEST(ScanInfo, SeriesInfoOfAVolume) {
  const fs::path dir = test::tempDir("info-series");
  writeSeries(dir);
  auto cat = scanFolder(dir);
  ASSERT_TRUE(cat.ok()) << cat.message();
  ASSERT_EQ(cat->allSeries().size(), 1u);
  std::vector<LoadError> errors;
  const InfoJson j = seriesInfo(*cat->allSeries().front(), errors);
  EXPECT_TRUE(errors.empty());
  const InfoJson expected = writtenSeriesAnd({
      {"slices", 3},
      {"size", {4, 3, 3}},
      {"spacing", {0.8, 0.7, 1.0}},
      {"origin", {-5.0, 10.0, 0.0}},
      {"orientation", {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}}},
      {"min", sliceMin(1)},
      {"max", sliceMin(3) + 47.0},
      {"mean", sliceMin(2) + 23.5},  // the three slices have equal weight
      {"warnings", InfoJson::array()},
  });
  EXPECT_EQ(keysOf(j), keysOf(expected));
  EXPECT_EQ(j, expected) << j.dump(2);
}

// A file that catalogues but does not decode: no volume, statistics over the
// images read, the file in `errors`.
TEST(ScanInfo, SeriesInfoWithAFileThatFails) {
  const fs::path dir = test::tempDir("info-series-broken");
  const auto files = writeSeries(dir, 2);
  auto cat = scanFolder(dir);
  ASSERT_TRUE(cat.ok()) << cat.message();
  ASSERT_TRUE(cat->errors.empty());
  ASSERT_EQ(cat->allSeries().size(), 1u);
  std::vector<LoadError> errors;
  const InfoJson j = seriesInfo(*cat->allSeries().front(), errors);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].file, files[1]);
  EXPECT_EQ(errors[0].reason.rfind("Pixel Data is 24 bytes", 0), 0u) << errors[0].reason;
  const InfoJson expected = writtenSeriesAnd({
      {"slices", 2},
      {"spacing", {0.8, 0.7, nullptr}},
      {"origin", nullptr},
      {"orientation", nullptr},
      {"min", sliceMin(1)},
      {"max", sliceMin(3) + 47.0},
      {"mean", (sliceMin(1) + sliceMin(3)) / 2.0 + 23.5},
      {"volume_error", "1 of 3 images could not be read; no volume built"},
  });
  EXPECT_EQ(keysOf(j), keysOf(expected));
  EXPECT_EQ(j, expected) << j.dump(2);
}

TEST(ScanInfo, CatalogueInfoListsCategoriesStudiesAndErrors) {
  const fs::path dir = test::tempDir("info-catalogue");
  writeSeries(dir);
  test::writeBytes(dir / "notes.txt", {'n', 'o', 't', 'e', 's'});
  auto cat = scanFolder(dir);
  ASSERT_TRUE(cat.ok()) << cat.message();
  const InfoJson j = catalogueInfo(*cat);
  EXPECT_EQ(keysOf(j), (std::vector<std::string>{"path", "dicomdir", "categories", "studies", "errors"}));
  EXPECT_EQ(j["path"], dir.string());
  EXPECT_EQ(j["dicomdir"], false);
  const InfoJson categories = {{{"name", "CT"},
                                {"entries",
                                 {{{"index", 0},
                                   {"series_instance_uid", "1.2.3.4.1"},
                                   {"modality", "CT"},
                                   {"description", "synthetic"},
                                   {"date", "20260101"},
                                   {"images", 3}}}}}};
  EXPECT_EQ(j["categories"], categories) << j["categories"].dump(2);
  ASSERT_EQ(j["studies"].size(), 1u);
  const InfoJson& study = j["studies"][0];
  EXPECT_EQ(keysOf(study), (std::vector<std::string>{"study_instance_uid", "description", "date", "series"}));
  EXPECT_EQ(study["study_instance_uid"], "1.2.3.4");
  EXPECT_EQ(study["date"], "20260101");
  ASSERT_EQ(study["series"].size(), 1u);
  const InfoJson& series = study["series"][0];
  EXPECT_EQ(keysOf(series).front(), "index");
  EXPECT_EQ(series["index"], 0);
  std::vector<LoadError> errors;
  InfoJson rest = series;
  rest.erase("index");
  EXPECT_EQ(rest, seriesInfo(*cat->allSeries().front(), errors));  // then the series' own keys
  ASSERT_EQ(j["errors"].size(), 1u);
  EXPECT_EQ(j["errors"][0]["file"], (dir / "notes.txt").string());
  EXPECT_EQ(j["errors"][0]["reason"], "not a DICOM file (too short, no DICM marker)");
}

// The phantom as the menu shows it: X-ray (two series), CT, MRI, newest first.
TEST(ScanInfo, CatalogueInfoOfThePhantom) {
  auto cat = scanFolder(test::phantomDir());
  ASSERT_TRUE(cat.ok()) << cat.message();
  const InfoJson j = catalogueInfo(*cat);
  EXPECT_TRUE(j["errors"].empty());
  std::vector<std::string> names;
  for (const auto& c : j["categories"]) names.push_back(c["name"]);
  EXPECT_EQ(names, (std::vector<std::string>{"X-ray", "CT", "MRI"}));
  ASSERT_EQ(j["categories"][0]["entries"].size(), 2u);
  EXPECT_EQ(j["categories"][0]["entries"][0]["date"], "20261105");
  EXPECT_EQ(j["categories"][0]["entries"][1]["date"], "20260914");
  std::vector<std::string> studyDates;
  for (const auto& st : j["studies"]) studyDates.push_back(st["date"]);
  EXPECT_EQ(studyDates, (std::vector<std::string>{"20261105", "20261102", "20261020", "20260914"}));
  const InfoJson& ct = j["studies"][1]["series"][0];
  EXPECT_EQ(ct["size"], InfoJson::array({phantom::kCtSize, phantom::kCtSize, phantom::kCtSlices}));
  EXPECT_EQ(ct["spacing"], InfoJson::array({phantom::kCtSpacing, phantom::kCtSpacing, phantom::kCtSpacing}));
  const double ctCorner = -(phantom::kCtSize * phantom::kCtSpacing) / 2.0 + phantom::kCtSpacing / 2.0;
  EXPECT_EQ(ct["origin"], InfoJson::array({ctCorner, ctCorner, -150.0}));
  EXPECT_EQ(ct["min"], -1000.0);  // air; the padding outside the reconstruction circle excluded
  // The CT study's second series (the menu's CT Next): the same slab in 3 mm slices.
  ASSERT_EQ(j["categories"][1]["entries"].size(), 2u);
  ASSERT_EQ(j["studies"][1]["series"].size(), 2u);
  const InfoJson& bone = j["studies"][1]["series"][1];
  EXPECT_EQ(bone["description"], "Abdomen bone 3 mm");
  EXPECT_EQ(bone["size"], InfoJson::array({phantom::kCtSize, phantom::kCtSize, phantom::kCtBoneSlices}));
  EXPECT_EQ(bone["spacing"],
            InfoJson::array({phantom::kCtSpacing, phantom::kCtSpacing, phantom::kCtBoneSliceSpacing}));
  const InfoJson& mr = j["studies"][2]["series"][0];
  EXPECT_EQ(mr["size"], InfoJson::array({phantom::kMrSize, phantom::kMrSize, phantom::kMrSlices}));
  // AP (320×224) and lateral (224×224), 1.25 mm pixels: two images, not a volume.
  // Every series is numbered as `--series N` picks it: its place in allSeries().
  const auto all = cat->allSeries();
  std::vector<bool> numbered(all.size(), false);
  for (const auto& st : j["studies"])
    for (const auto& se : st["series"]) {
      const std::size_t n = se["index"];
      ASSERT_LT(n, all.size());
      EXPECT_EQ(se["series_instance_uid"], all[n]->seriesInstanceUid);
      numbered[n] = true;
    }
  EXPECT_EQ(numbered, std::vector<bool>(all.size(), true));
  for (const auto& c : j["categories"])
    for (const auto& e : c["entries"])
      EXPECT_EQ(e["series_instance_uid"], all[e["index"].get<std::size_t>()]->seriesInstanceUid);
  const InfoJson& dx = j["studies"][0]["series"][0];
  EXPECT_EQ(dx["images"], 2);
  EXPECT_EQ(dx["slices"], 2);
  EXPECT_EQ(dx["spacing"], InfoJson::array({1.25, 1.25, nullptr}));
  EXPECT_EQ(dx["origin"], nullptr);
  EXPECT_FALSE(dx.contains("volume_error"));
}

TEST(ScanInfo, ImageInfoTextIsOneKeyValueLineEach) {
  const InfoJson j = {{"file", "a.dcm"}, {"rows", 3}, {"rescale", {1.0, -1024.0}}, {"signed", false}};
  EXPECT_EQ(imageInfoText(j),
            "file                   a.dcm\n"
            "rows                   3\n"
            "rescale                [1.0,-1024.0]\n"
            "signed                 false\n");
}

// Each series line leads with the N of `--series N`.
TEST(ScanInfo, CatalogueInfoTextListsSeriesThenErrors) {
  const InfoJson series = {{{"index", 1},
                            {"category", "CT"},
                            {"date", "20261102"},
                            {"modality", "CT"},
                            {"description", "Abdomen"},
                            {"images", 96},
                            {"size", {256, 256, 96}},
                            {"spacing", {1.5, 1.5, 1.5}},
                            {"warnings", {"gantry tilt"}}},
                           {{"index", 0},
                            {"category", "X-ray"},
                            {"date", ""},
                            {"modality", "DX"},
                            {"description", "AP"},
                            {"images", 2},
                            {"volume_error", "1 of 2 images could not be read; no volume built"}}};
  const InfoJson j = {{"path", "/p"},
                      {"studies", {{{"series", series}}}},
                      {"errors", {{{"file", "/p/x"}, {"reason", "not a DICOM file"}}}}};
  EXPECT_EQ(catalogueInfoText(j),
            "/p: 1 study, 1 error\n"
            "  [1] CT     2026-11-02  CT   Abdomen  (96 images, [256,256,96] voxels of [1.5,1.5,1.5] mm)\n"
            "         warning: gantry tilt\n"
            "  [0] X-ray  (no date)  DX   AP  (2 images)\n"
            "         volume: 1 of 2 images could not be read; no volume built\n"
            "  error: /p/x: not a DICOM file\n");
}

}  // namespace
}  // namespace ts::scans
