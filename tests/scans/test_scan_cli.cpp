// `toolsight scan info|export|phantom` as a user runs them.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "scan_test_support.hpp"
#include "scans/dicom_writer.hpp"
#include "scans/display.hpp"
#include "scans/phantom.hpp"
#include "scans/series_volume.hpp"

namespace ts::scans {
namespace {
namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::string kTool = std::string(TOOLSIGHT_BINARY_DIR) + "/app/toolsight";

int tool(const std::string& args, std::string& out) { return test::runCommand(kTool + " " + args, out); }
std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

using test::filesIn;

TEST(ScanCli, InfoJsonOnOneFile) {
  const fs::path f = test::phantomDir() / "CT" / "CT0033";
  std::string out;
  ASSERT_EQ(tool("scan info --json " + q(f), out), 0) << out;
  const Json j = Json::parse(out);
  auto im = readScanImage(f);
  ASSERT_TRUE(im.ok());
  const ValueStats s = computeStats(*im);
  EXPECT_EQ(j["modality"], "CT");
  EXPECT_EQ(j["rows"], 256);
  EXPECT_EQ(j["columns"], 256);
  EXPECT_EQ(j["frames"], 1);
  EXPECT_EQ(j["photometric"], "MONOCHROME2");
  EXPECT_EQ(j["transfer_syntax"], "1.2.840.10008.1.2.1");
  EXPECT_EQ(j["bits_allocated"], 16);
  EXPECT_EQ(j["rescale"], Json::array({1.0, -1024.0}));
  EXPECT_EQ(j["window"], Json::array({40.0, 400.0}));
  EXPECT_DOUBLE_EQ(j["min"].get<double>(), s.min);
  EXPECT_DOUBLE_EQ(j["max"].get<double>(), s.max);
  EXPECT_NEAR(j["mean"].get<double>(), s.mean, 1e-9);
  EXPECT_EQ(s.min, -1000.0);  // padding (-1024) excluded
}

// An RT dose grid in explicit VR big endian: values in Gy (stored × Dose Grid Scaling).
TEST(ScanCli, InfoJsonOnAnRtDoseGridAppliesDoseGridScaling) {
  const fs::path f = test::tempDir("cli-rtdose") / "dose";
  DicomWriteOptions options;
  options.transferSyntaxUid = kExplicitVrBigEndian;
  ASSERT_TRUE(
      writeScanImage(test::rtDoseGrid({795000, 1254000, 0x00120160, 1000000}, 2.0e-5, 2, 1, 2), f, options)
          .ok());
  std::string out;
  ASSERT_EQ(tool("scan info --json " + q(f), out), 0) << out;
  const Json j = Json::parse(out);
  EXPECT_EQ(j["modality"], "RTDOSE");
  EXPECT_EQ(j["frames"], 2);
  EXPECT_EQ(j["bits_allocated"], 32);
  ASSERT_TRUE(j.contains("dose_grid_scaling")) << out;
  EXPECT_EQ(j.at("dose_grid_scaling").get<double>(), 2.0e-5);
  EXPECT_NEAR(j["min"].get<double>(), 15.9, 1e-5);   // 795 000 × 2e-5 Gy
  EXPECT_NEAR(j["max"].get<double>(), 25.08, 1e-5);  // 1 254 000 × 2e-5 Gy
  EXPECT_NEAR(j["mean"].get<double>(), (15.9 + 25.08 + 23.6 + 20.0) / 4.0, 1e-5);
}

TEST(ScanCli, InfoJsonOnThePatientFolder) {
  std::string out;
  ASSERT_EQ(tool("scan info --json " + q(test::phantomDir()), out), 0) << out;
  const Json j = Json::parse(out);
  EXPECT_TRUE(j["errors"].empty());
  ASSERT_EQ(j["studies"].size(), 4u);
  ASSERT_EQ(j["categories"].size(), 3u);
  EXPECT_EQ(j["categories"][0]["name"], "X-ray");
  EXPECT_EQ(j["categories"][0]["entries"][0]["date"], "20261105");
  int ctSeries = 0;
  for (const auto& st : j["studies"])
    for (const auto& se : st["series"]) {
      if (se["modality"] != "CT") continue;
      ++ctSeries;
      const bool bone = se["description"] == "Abdomen bone 3 mm";  // the 3 mm series over the same slab
      EXPECT_EQ(se["slices"], bone ? 48 : 96);
      EXPECT_EQ(se["spacing"], Json::array({1.5, 1.5, bone ? 3.0 : 1.5}));
      EXPECT_EQ(se["origin"], Json::array({-191.25, -191.25, bone ? -149.25 : -150.0}));
      EXPECT_EQ(se["orientation"], Json::array({Json::array({1.0, 0.0, 0.0}), Json::array({0.0, 1.0, 0.0})}));
      EXPECT_EQ(se["min"], -1000.0);
      EXPECT_GT(se["mean"].get<double>(), -1000.0);
    }
  EXPECT_EQ(ctSeries, 2);
}

TEST(ScanCli, InfoListsFailedFilesAndFailsOnABadFile) {
  const fs::path dir = test::tempDir("cli-bad");
  fs::copy(test::phantomDir() / "DX", dir / "DX");
  std::ofstream(dir / "DX" / "broken") << "not dicom at all";
  std::string out;
  ASSERT_EQ(tool("scan info --json " + q(dir), out), 0) << out;
  const Json j = Json::parse(out);
  ASSERT_EQ(j["errors"].size(), 1u);
  EXPECT_EQ(j["errors"][0]["file"], (dir / "DX" / "broken").string());
  EXPECT_NE(j["errors"][0]["reason"].get<std::string>().find("not a DICOM file"), std::string::npos);
  EXPECT_EQ(j["studies"].size(), 2u);

  ASSERT_EQ(tool("scan info " + q(dir / "DX" / "broken"), out), 2);
  EXPECT_EQ(out, "error: " + (dir / "DX" / "broken").string() +
                     ": not a DICOM file (no DICM marker and no recognisable first element)\n");
}

// The fuzz reproducer on which GDCM aborted (elements out of tag order): one
// error line naming the file and the offending tag, exit 2.
TEST(ScanCli, InfoRefusesElementsOutOfTagOrderInOneLine) {
  const fs::path f = fs::path(TOOLSIGHT_SOURCE_DIR) / "tests/fuzz/corpus/dicom/out_of_order.dcm";
  std::string out;
  ASSERT_EQ(tool("scan info " + q(f), out), 2) << out;
  EXPECT_EQ(out,
            "error: " + f.string() +
                ": element (0028,0004) at byte 500 follows (ff81,0002) (data elements must ascend by tag, "
                "each at most once: PS3.5 7.1)\n");
}

// `scan view --out`: the scan view of the CT series rendered once off-screen
// (the window path is tested under Xvfb in test_window); bad arguments fail
// with one line and exit 2, writing nothing.
TEST(ScanCli, ViewRendersTheScanViewOffscreen) {
  const fs::path dir = test::tempDir("cli-view");
  std::string out;
  const fs::path png = dir / "view.png";
  ASSERT_EQ(tool("scan view " + q(test::phantomDir() / "CT") + " --size 512x384 --out " + q(png), out), 0)
      << out;
  const cv::Mat img = cv::imread(png.string());
  ASSERT_EQ(img.cols, 512);
  ASSERT_EQ(img.rows, 384);
  // The slice fills the middle; the corners hold black letterbox (labels aside).
  cv::Mat grey;
  cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::mean(grey(cv::Rect(156, 92, 200, 200)))[0], 20.0);
  EXPECT_EQ(grey.at<unsigned char>(383 - 30, 30), 0);

  const fs::path none = dir / "none.png";
  EXPECT_EQ(tool("scan view " + q(test::phantomDir() / "CT") + " --series 7 --out " + q(none), out), 2);
  EXPECT_NE(out.find("--series 7 out of range"), std::string::npos) << out;
  EXPECT_EQ(tool("scan view " + q(test::phantomDir() / "CT") + " --size 12x12 --out " + q(none), out), 2);
  EXPECT_NE(out.find("--size 12x12"), std::string::npos) << out;
  EXPECT_EQ(tool("scan view " + q(dir / "missing") + " --out " + q(none), out), 2);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  EXPECT_FALSE(fs::exists(none));
}

// `scan view --slice N --window C,W`: the view opens on slice N with that
// window. The phantom CT opens on its middle slice (index 48) with its file's
// window (40, 400), so asking for those renders the same pixels as asking for
// nothing; another slice or window renders different ones.
TEST(ScanCli, ViewTakesTheSliceAndTheWindow) {
  const fs::path dir = test::tempDir("cli-view-slice");
  const std::string ct = q(test::phantomDir() / "CT") + " --size 256x192 --out ";
  std::string out;
  const auto render = [&](const std::string& flags, const std::string& name) {
    EXPECT_EQ(tool("scan view " + ct + q(dir / name) + flags, out), 0) << out;
    cv::Mat img = cv::imread((dir / name).string(), cv::IMREAD_UNCHANGED);
    EXPECT_FALSE(img.empty()) << name;
    return img;
  };
  const auto same = [](const cv::Mat& a, const cv::Mat& b) {
    return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
  };
  const cv::Mat opened = render("", "default.png");
  EXPECT_TRUE(same(render(" --slice 48 --window 40,400", "asked.png"), opened));
  EXPECT_FALSE(same(render(" --slice 0", "first.png"), opened));
  EXPECT_FALSE(same(render(" --window 300,1500", "wide.png"), opened));

  EXPECT_EQ(tool("scan view " + ct + q(dir / "none.png") + " --slice 96", out), 2);
  EXPECT_EQ(out, "error: " + (test::phantomDir() / "CT").string() +
                     ": slice 96 out of range (the series has 96 slices)\n");
  EXPECT_FALSE(fs::exists(dir / "none.png"));
}

TEST(ScanCli, ExportWritesTheWindowedSliceInPositionOrder) {
  const fs::path dir = test::tempDir("cli-export");
  std::string out;
  ASSERT_EQ(
      tool("scan export " + q(test::phantomDir() / "CT") + " --slice 10 --out " + q(dir / "s10.png"), out), 0)
      << out;
  ASSERT_EQ(tool("scan export " + q(test::phantomDir() / "CT") + " --slice 10 --window 300,1500 --out " +
                     q(dir / "w.png"),
                 out),
            0)
      << out;
  const cv::Mat png = cv::imread((dir / "s10.png").string(), cv::IMREAD_UNCHANGED);
  const cv::Mat png2 = cv::imread((dir / "w.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(png.rows, 256);
  ASSERT_EQ(png.cols, 256);
  ASSERT_EQ(png.type(), CV_8UC1);
  const SeriesVolume v = phantom::ctVolume();
  const std::size_t per = 256u * 256u;
  const Image8 expected =
      renderGrey(v.voxels.data() + 10 * per, 256, 256, Window{40, 400}, false, v.padding.data() + 10 * per);
  const Image8 expected2 =
      renderGrey(v.voxels.data() + 10 * per, 256, 256, Window{300, 1500}, false, v.padding.data() + 10 * per);
  EXPECT_EQ(std::vector<std::uint8_t>(png.data, png.data + per), expected.pixels);
  EXPECT_EQ(std::vector<std::uint8_t>(png2.data, png2.data + per), expected2.pixels);
  EXPECT_FALSE(fs::exists(dir / "s10.part.png"));
  // Out of range: exit 2, no file.
  EXPECT_EQ(
      tool("scan export " + q(test::phantomDir() / "CT") + " --slice 96 --out " + q(dir / "no.png"), out), 2);
  EXPECT_NE(out.find("out of range"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "no.png"));
}

TEST(ScanCli, ExportPicksASeriesInAFolderOfSeveral) {
  const fs::path dir = test::tempDir("cli-series");
  std::string out;
  // DX/ holds the AP + lateral series (newest) and the older AP.
  EXPECT_EQ(tool("scan export " + q(test::phantomDir() / "DX") + " --out " + q(dir / "a.png"), out), 2);
  EXPECT_NE(out.find("holds 2 series"), std::string::npos) << out;
  ASSERT_EQ(
      tool("scan export " + q(test::phantomDir() / "DX") + " --series 1 --out " + q(dir / "old.png"), out), 0)
      << out;
  ASSERT_EQ(tool("scan export " + q(test::phantomDir() / "DX") + " --series 0 --slice 1 --out " +
                     q(dir / "lat.png"),
                 out),
            0)
      << out;
  const cv::Mat old = cv::imread((dir / "old.png").string(), cv::IMREAD_UNCHANGED);
  const cv::Mat lat = cv::imread((dir / "lat.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(old.cols, 160);  // the 8-bit AP
  EXPECT_EQ(old.rows, 112);
  EXPECT_EQ(lat.cols, 224);  // image 1 of the newest series (InstanceNumber order): the lateral
  EXPECT_EQ(lat.rows, 224);
}

TEST(ScanCli, PhantomIsDeterministicAcrossRuns) {
  const fs::path dir = test::tempDir("cli-phantom");
  std::string out;
  ASSERT_EQ(tool("scan phantom --out " + q(dir), out), 0) << out;
  for (const char* sub : {"CT", "CTB", "MR", "DX"}) {
    const auto a = filesIn(test::phantomDir() / sub);
    const auto b = filesIn(dir / sub);
    ASSERT_EQ(a.size(), b.size()) << sub;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].filename(), b[i].filename());
      EXPECT_EQ(test::readBytes(a[i]), test::readBytes(b[i])) << b[i];
    }
  }
}

}  // namespace
}  // namespace ts::scans
