#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/interaction/contour_job.hpp"

namespace ts::interaction {

namespace {

namespace fs = std::filesystem;

const cv::Size kVga(640, 480);

std::string parseError(const std::string& csv) {
  const auto r = parseSeedsCsv(csv, "seeds.csv", kVga);
  return r.ok() ? "ok" : r.message();
}

struct TempDir {
  fs::path path = fs::temp_directory_path() /
                  ("toolsight_contour_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return path / name;
  }
};

// A 200 px square of seeds (20 mm at 50 mm depth), joined straight.
ContourJobOptions squareOf3dSeeds(const TempDir& dir) {
  ContourJobOptions o;
  o.seeds =
      dir.write("s.csv", "u,v,x,y,z\n100,100,0,0,50\n300,100,20,0,50\n300,300,20,20,50\n100,300,0,20,50\n");
  o.size = "640x480";
  o.polygon = true;
  return o;
}

}  // namespace

TEST(SeedsCsv, ReadsTwoAndFiveColumnRows) {
  const auto two = parseSeedsCsv("u,v\n10,20\n 30 , 40\n50,60\n\n", "s.csv", kVga);
  ASSERT_TRUE(two.ok()) << two.message();
  EXPECT_EQ(two->px.size(), 3u);
  EXPECT_EQ(two->px[1], Eigen::Vector2d(30, 40));
  EXPECT_TRUE(two->mm.empty());
  const auto five =
      parseSeedsCsv("u,v,x,y,z\r\n10,20,1,2,80\r\n30,40,3,4,80\r\n50,60,5,6,81\r\n", "s.csv", kVga);
  ASSERT_TRUE(five.ok()) << five.message();
  ASSERT_EQ(five->mm.size(), 3u);
  EXPECT_EQ(five->mm[2], Eigen::Vector3d(5, 6, 81));
}

TEST(SeedsCsv, OneClearLinePerMistake) {
  EXPECT_EQ(parseError("u,v\n1,1\n2,2\n"), "seeds.csv: 2 seeds; a contour needs at least 3");
  EXPECT_EQ(parseError("u,v\n1,1\n2,abc\n3,3\n"), "seeds.csv: line 3: field 2 'abc' is not a number");
  EXPECT_EQ(parseError("u,v\n1,1\n2,2,3\n"), "seeds.csv: line 3: 3 fields; expected u,v or u,v,x,y,z");
  EXPECT_EQ(parseError("u,v\n1,1\n2,2,0,0,1\n"), "seeds.csv: line 3: 5 fields, earlier rows have 2");
  EXPECT_EQ(parseError("u,v\n1,1\n640,2\n3,3\n"),
            "seeds.csv: line 3: seed (640, 2) is outside the 640x480 image");
  EXPECT_EQ(parseError("u,v\n1,1\n5,-1\n3,3\n"),
            "seeds.csv: line 3: seed (5, -1) is outside the 640x480 image");
  EXPECT_EQ(parseError("u,v\n1,1\n5,5\n5,5\n9,1\n"),
            "seeds.csv: lines 3 and 4: the same seed (5, 5) twice in a row");
  EXPECT_EQ(parseError("u,v\n1,1\n5,5\n9,1\n1,1\n"),
            "seeds.csv: lines 5 and 2: the same seed (1, 1) twice in a row (the last joins the first)");
}

TEST(ImageSize, WidthByHeight) {
  const auto s = parseImageSize("640x480");
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(*s, kVga);
  for (const char* bad : {"640", "640x", "x480", "0x480", "640x-1", "64ax480"}) {
    const auto r = parseImageSize(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.message(), std::string("--size: '") + bad + "' is not WxH (e.g. 640x480)");
  }
}

TEST(ContourJob, SquareAgainstItsOwnMaskWithMillimetres) {
  TempDir dir;
  ContourJobOptions o = squareOf3dSeeds(dir);
  cv::Mat truth(480, 640, CV_8UC1, cv::Scalar(0));
  cv::rectangle(truth, cv::Rect(100, 100, 200, 200), cv::Scalar(255), cv::FILLED);
  cv::imwrite((dir.path / "truth.png").string(), truth);
  o.truth = dir.path / "truth.png";
  const auto r = runContourJob(o);
  ASSERT_TRUE(r.ok()) << r.message();
  const auto j = contourJson(*r);
  EXPECT_EQ(
      j.dump(),
      R"({"seeds":4,"area_px":40000.0,"area_mm2":400.0,"area_polygon_px":40000.0,"truth_area_px":40000.0,)"
      R"("area_error_pct":0.0,"iou":1.0,"dice":1.0,"mean_distance_px":0.0,"hausdorff_px":0.0})");
  EXPECT_EQ(r->mask.type(), CV_8UC1);
  EXPECT_EQ(r->mask.size(), kVga);
  const auto png = encodeMaskPng(r->mask);
  ASSERT_TRUE(png.ok());
  const cv::Mat back = cv::imdecode(*png, cv::IMREAD_UNCHANGED);
  EXPECT_EQ(back.channels(), 1);
  EXPECT_EQ(cv::countNonZero(back != truth), 0);
}

// Refined by the snake, the pixel area is the refined curve's; the mm² (no camera to lift the
// refined curve) is the seeds' curve's, and the JSON names it so rather than as the contour's.
TEST(ContourJob, RefinedTheMillimetreAreaIsNamedAsTheSeedsCurves) {
  TempDir dir;
  ContourJobOptions o = squareOf3dSeeds(dir);
  cv::Mat frame(480, 640, CV_8UC3, cv::Scalar(40, 40, 40));
  cv::rectangle(frame, cv::Rect(110, 110, 180, 180), cv::Scalar(220, 220, 220), cv::FILLED);
  cv::imwrite((dir.path / "frame.png").string(), frame);
  o.image = dir.path / "frame.png";
  o.refine = "snake";
  const auto r = runContourJob(o);
  ASSERT_TRUE(r.ok()) << r.message();
  const auto j = contourJson(*r);
  EXPECT_FALSE(j.contains("area_mm2")) << j.dump();
  ASSERT_TRUE(j.contains("seed_curve_area_mm2")) << j.dump();
  EXPECT_DOUBLE_EQ(j["seed_curve_area_mm2"].get<double>(), 400.0);
  EXPECT_LT(j["area_px"].get<double>(), 40000.0);  // drawn in towards the bright square's edge
}

TEST(ContourJob, ImageOfAnotherSizeAndBadRefineAreRefused) {
  TempDir dir;
  ContourJobOptions o;
  o.seeds = dir.write("s.csv", "u,v\n100,100\n300,100\n300,300\n100,300\n");
  o.size = "640x480";
  cv::imwrite((dir.path / "small.png").string(), cv::Mat(240, 320, CV_8UC3, cv::Scalar(0, 0, 0)));
  o.image = dir.path / "small.png";
  o.refine = "snake";
  auto r = runContourJob(o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.message(), (dir.path / "small.png").string() + ": image is 320x240, --size says 640x480");
  o.refine = "levelset";
  r = runContourJob(o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.message(), "--refine: unknown method 'levelset' (known: snake)");
  o.refine = "snake";
  o.image.clear();
  r = runContourJob(o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.message(), "--refine: needs --image");
  o.refine.clear();
  o.seeds = dir.path / "missing.csv";
  r = runContourJob(o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.message(), (dir.path / "missing.csv").string() + ": cannot read");
}

}  // namespace ts::interaction
