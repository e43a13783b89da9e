// The one camera model: projection against cv::projectPoints (an independent
// reference) for every OpenCV coefficient set, the undistortion round trip,
// and the --calibration file (round trip, OpenCV samples' files, errors with
// exact messages naming the file and the key).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <string>

#include "app/camera/camera_file.hpp"
#include "app/camera/camera_model.hpp"

namespace ts::camera {
namespace {

namespace fs = std::filesystem;

fs::path scratchDir(const std::string& name) {
  const fs::path dir =
      fs::path(TOOLSIGHT_BINARY_DIR) / "test-output" / "camera" / (name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

// A wide-angle endoscope: strong barrel distortion, off-centre principal point.
CameraModel endoscope(std::vector<double> distortion) {
  CameraModel m;
  m.fx = 512.0;
  m.fy = 498.0;
  m.cx = 322.3;
  m.cy = 237.8;
  m.distortion = std::move(distortion);
  return m;
}

const std::vector<double> k5 = {-0.28, 0.08, 0.0012, -0.0007, -0.011};
const std::vector<double> k8 = {-0.28, 0.08, 0.0012, -0.0007, -0.011, 0.05, -0.02, 0.004};
const std::vector<double> k12 = {-0.28, 0.08,  0.0012, -0.0007, -0.011, 0.05,
                                 -0.02, 0.004, 0.003,  -0.001,  -0.002, 0.0008};
const std::vector<double> k14 = {-0.28, 0.08,  0.0012, -0.0007, -0.011, 0.05, -0.02,
                                 0.004, 0.003, -0.001, -0.002,  0.0008, 0.02, -0.015};

// Points in front of the camera whose images span the frame to its corners.
std::vector<cv::Point3d> frameSpanningPoints() {
  std::vector<cv::Point3d> pts;
  for (double z : {30.0, 100.0})
    for (double u = -0.6; u <= 0.6001; u += 0.15)
      for (double v = -0.45; v <= 0.4501; v += 0.15) pts.emplace_back(u * z, v * z, z);
  return pts;
}

class ProjectionAgainstOpenCv : public ::testing::TestWithParam<std::vector<double>> {};

TEST_P(ProjectionAgainstOpenCv, MatchesProjectPointsTo1e9Px) {
  const CameraModel m = endoscope(GetParam());
  const auto pts = frameSpanningPoints();
  std::vector<cv::Point2d> reference;
  cv::projectPoints(pts, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cameraMatrix(m), distortionCoefficients(m),
                    reference);
  ASSERT_EQ(reference.size(), pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector2d px = m.project({pts[i].x, pts[i].y, pts[i].z});
    EXPECT_NEAR(px.x(), reference[i].x, 1e-9) << i;
    EXPECT_NEAR(px.y(), reference[i].y, 1e-9) << i;
  }
}

TEST_P(ProjectionAgainstOpenCv, UndistortInvertsProjectTo1e9) {
  const CameraModel m = endoscope(GetParam());
  for (const auto& p : frameSpanningPoints()) {
    const Eigen::Vector2d xn = m.pixelToNormalized(m.project({p.x, p.y, p.z}));
    EXPECT_NEAR(xn.x(), p.x / p.z, 1e-9);
    EXPECT_NEAR(xn.y(), p.y / p.z, 1e-9);
    const Eigen::Vector3d r = m.ray(m.project({p.x, p.y, p.z}));
    EXPECT_NEAR(r.dot(Eigen::Vector3d(p.x, p.y, p.z).normalized()), 1.0, 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(CoefficientSets, ProjectionAgainstOpenCv, ::testing::Values(k5, k8, k12, k14),
                         [](const auto& paramInfo) { return "k" + std::to_string(paramInfo.param.size()); });

TEST(CameraModel, FourCoefficientsAreTheFiveWithK3Zero) {
  const CameraModel four = endoscope({-0.28, 0.08, 0.0012, -0.0007});
  const CameraModel five = endoscope({-0.28, 0.08, 0.0012, -0.0007, 0.0});
  const Eigen::Vector3d p{21.0, -14.0, 40.0};
  EXPECT_EQ(four.project(p), five.project(p));
}

TEST(CameraModel, NoDistortionIsThePinhole) {
  const CameraModel m = endoscope({0, 0, 0, 0, 0});
  EXPECT_FALSE(m.hasDistortion());
  const Eigen::Vector2d px = m.project({10.0, -5.0, 50.0});
  EXPECT_DOUBLE_EQ(px.x(), 512.0 * 0.2 + 322.3);
  EXPECT_DOUBLE_EQ(px.y(), 498.0 * -0.1 + 237.8);
}

TEST(CameraModel, FovOrFrameCoversTheFrameWithoutACircle) {
  CameraModel m;  // 640x480
  const FovCircle frame = m.fovOrFrame();
  EXPECT_DOUBLE_EQ(frame.cx, 319.5);
  EXPECT_DOUBLE_EQ(frame.cy, 239.5);
  EXPECT_DOUBLE_EQ(frame.radius, std::hypot(319.5, 239.5) + 1.0);
  m.fov = FovCircle{300, 200, 150};
  EXPECT_DOUBLE_EQ(m.fovOrFrame().radius, 150);
}

TEST(CameraModel, DefaultCameraScalesWithTheFrame) {
  const CameraModel full = defaultCamera(640, 480);
  EXPECT_EQ(full.fx, 500.0);
  EXPECT_EQ(full.fy, 500.0);
  EXPECT_EQ(full.cx, 319.5);
  EXPECT_EQ(full.cy, 239.5);
  const CameraModel half = defaultCamera(320, 240);
  EXPECT_EQ(half.width, 320);
  EXPECT_EQ(half.height, 240);
  EXPECT_EQ(half.fx, 250.0);
  EXPECT_EQ(half.fy, 250.0);
  EXPECT_EQ(half.cx, 159.5);
  EXPECT_EQ(half.cy, 119.5);
  EXPECT_TRUE(half.distortion.empty());
  EXPECT_FALSE(half.fov.has_value());
}

TEST(CameraFile, YamlRoundTripKeepsEveryField) {
  const auto dir = scratchDir("round_trip");
  CameraModel m = endoscope(k14);
  m.rms = 0.123;
  m.views = 12;
  m.fov = FovCircle{321.5, 240.25, 251.75};
  ASSERT_TRUE(saveCameraModel(m, dir / "cam.yml").ok());
  auto back = loadCameraModel(dir / "cam.yml");
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(back->width, 640);
  EXPECT_EQ(back->height, 480);
  EXPECT_EQ(back->fx, m.fx);
  EXPECT_EQ(back->fy, m.fy);
  EXPECT_EQ(back->cx, m.cx);
  EXPECT_EQ(back->cy, m.cy);
  EXPECT_EQ(back->distortion, m.distortion);
  EXPECT_EQ(back->rms.value(), 0.123);
  EXPECT_EQ(back->views.value(), 12);
  ASSERT_TRUE(back->fov.has_value());
  EXPECT_EQ(back->fov->cx, 321.5);
  EXPECT_EQ(back->fov->cy, 240.25);
  EXPECT_EQ(back->fov->radius, 251.75);
  int files = 0;  // nothing but the file itself (no temporary)
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
  cv::FileStorage stored((dir / "cam.yml").string(), cv::FileStorage::READ);
  for (const char* key : {"image_width", "image_height", "camera_matrix", "distortion_coefficients", "rms",
                          "views", "fov_center", "fov_radius"})
    EXPECT_FALSE(stored[key].empty()) << key;
}

TEST(CameraFile, RectangularCameraHasNoFovKeys) {
  const auto dir = scratchDir("no_fov");
  ASSERT_TRUE(saveCameraModel(endoscope(k5), dir / "cam.yml").ok());
  auto back = loadCameraModel(dir / "cam.yml");
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_FALSE(back->fov.has_value());
  EXPECT_FALSE(back->rms.has_value());
  cv::FileStorage stored((dir / "cam.yml").string(), cv::FileStorage::READ);
  EXPECT_TRUE(stored["fov_center"].empty());
  EXPECT_TRUE(stored["fov_radius"].empty());
}

// OpenCV's samples/cpp/calibration.cpp writes a 5x1 column and no size.
TEST(CameraFile, ReadsOpenCvSamplesFileAndTakesTheSizeFromThePrincipalPoint) {
  const auto dir = scratchDir("minimal");
  writeText(dir / "minimal.yml", R"(%YAML:1.0
---
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 6.5746697944293521e+02, 0., 3.1950000000000000e+02, 0.,
       6.5746697944293521e+02, 2.3950000000000000e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   data: [ -4.1802327176423804e-01, 5.0715244063187526e-01, 0., 0.,
       -5.7843597214487474e-01 ]
)");
  auto m = loadCameraModel(dir / "minimal.yml");
  ASSERT_TRUE(m.ok()) << m.message();
  EXPECT_EQ(m->fx, 657.46697944293521);
  EXPECT_EQ(m->cy, 239.5);
  ASSERT_EQ(m->distortion.size(), 5U);
  EXPECT_EQ(m->distortion[4], -0.57843597214487474);
  EXPECT_EQ(m->width, 640);
  EXPECT_EQ(m->height, 480);
  EXPECT_FALSE(m->rms.has_value());
  EXPECT_FALSE(m->fov.has_value());
}

TEST(CameraFile, ReadsSamplesNamesForRmsAndViews) {
  const auto dir = scratchDir("samples_names");
  writeText(dir / "out_camera_data.yml", R"(%YAML:1.0
---
nr_of_frames: 25
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 500., 0., 320., 0., 500., 240., 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 4
   dt: f
   data: [ -0.1, 0.01, 0., 0. ]
avg_reprojection_error: 0.25
)");
  auto m = loadCameraModel(dir / "out_camera_data.yml");
  ASSERT_TRUE(m.ok()) << m.message();
  EXPECT_EQ(m->rms.value(), 0.25);
  EXPECT_EQ(m->views.value(), 25);
  ASSERT_EQ(m->distortion.size(), 4U);
  EXPECT_NEAR(m->distortion[0], -0.1, 1e-7);  // stored as float
}

// Written by calibrateCamera with CALIB_RATIONAL_MODEL | CALIB_THIN_PRISM_MODEL | CALIB_TILTED_MODEL.
TEST(CameraFile, ReadsEightTwelveAndFourteenCoefficients) {
  const auto dir = scratchDir("sets");
  for (const auto& set : {k8, k12, k14}) {
    std::string data;
    for (double c : set) data += (data.empty() ? "" : ", ") + std::to_string(c);
    const fs::path p = dir / ("k" + std::to_string(set.size()) + ".yml");
    writeText(p,
              "%YAML:1.0\n---\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
              "   data: [ 512., 0., 322.3, 0., 498., 237.8, 0., 0., 1. ]\n"
              "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: " +
                  std::to_string(set.size()) + "\n   dt: d\n   data: [ " + data + " ]\n");
    auto m = loadCameraModel(p);
    ASSERT_TRUE(m.ok()) << m.message();
    EXPECT_EQ(m->distortion.size(), set.size());
    EXPECT_NEAR(m->distortion.back(), set.back(), 1e-6);
  }
}

struct BadFile {
  const char* name;
  std::string text;
  std::string expected;  // the whole message after "<file>: "
};

class CameraFileErrors : public ::testing::TestWithParam<BadFile> {};

TEST_P(CameraFileErrors, NameTheFileAndTheKey) {
  const auto dir = scratchDir(std::string("bad_") + GetParam().name);
  const auto path = dir / (std::string(GetParam().name) + ".yml");
  writeText(path, GetParam().text);
  auto m = loadCameraModel(path);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.message(), path.string() + ": " + GetParam().expected);
}

std::string matrix(const char* key, int rows, int cols, const std::string& data) {
  return std::string(key) + ": !!opencv-matrix\n   rows: " + std::to_string(rows) +
         "\n   cols: " + std::to_string(cols) + "\n   dt: d\n   data: [ " + data + " ]\n";
}
const std::string kHeader = "%YAML:1.0\n---\n";
const std::string kK = matrix("camera_matrix", 3, 3, "500., 0., 320., 0., 500., 240., 0., 0., 1.");
const std::string kD = matrix("distortion_coefficients", 1, 5, "0., 0., 0., 0., 0.");

INSTANTIATE_TEST_SUITE_P(
    Keys, CameraFileErrors,
    ::testing::Values(
        BadFile{"no_k", kHeader + kD, "camera_matrix: missing"},
        BadFile{"no_d", kHeader + kK, "distortion_coefficients: missing"},
        BadFile{"bad_k", kHeader + matrix("camera_matrix", 2, 3, "500., 0., 320., 0., 500., 240.") + kD,
                "camera_matrix: expected a 3x3 matrix, got 2x3"},
        BadFile{"skew",
                kHeader + matrix("camera_matrix", 3, 3, "500., 0.5, 320., 0., 500., 240., 0., 0., 1.") + kD,
                "camera_matrix: skew is not supported (element (0,1) must be 0, got 0.500000)"},
        BadFile{"not_pinhole",
                kHeader + matrix("camera_matrix", 3, 3, "500., 0., 320., 0., 500., 240., 0., 0., 2.") + kD,
                "camera_matrix: expected [fx 0 cx; 0 fy cy; 0 0 1]"},
        BadFile{"neg_f",
                kHeader + matrix("camera_matrix", 3, 3, "-500., 0., 320., 0., 500., 240., 0., 0., 1.") + kD,
                "camera_matrix: focal lengths must be positive, got fx -500.000000, fy 500.000000"},
        BadFile{"three", kHeader + kK + matrix("distortion_coefficients", 1, 3, "0., 0., 0."),
                "distortion_coefficients: expected 4, 5, 8, 12 or 14 values, got 3"},
        BadFile{"six", kHeader + kK + matrix("distortion_coefficients", 1, 6, "0., 0., 0., 0., 0., 0."),
                "distortion_coefficients: expected 4, 5, 8, 12 or 14 values, got 6"},
        BadFile{"two_rows",
                kHeader + kK + matrix("distortion_coefficients", 2, 4, "0., 0., 0., 0., 0., 0., 0., 0."),
                "distortion_coefficients: expected a 1xN or Nx1 matrix, got 2x4"},
        BadFile{"half_size", kHeader + "image_width: 640\n" + kK + kD,
                "image_height: missing (image_width and image_height go together)"},
        BadFile{"zero_width", kHeader + "image_width: 0\nimage_height: 480\n" + kK + kD,
                "image_width: expected a positive integer"},
        BadFile{"bad_fov", kHeader + kK + kD + "fov_center: [ 320. ]\nfov_radius: 200.\n",
                "fov_center: expected 2 values, got 1"},
        BadFile{"fov_no_radius", kHeader + kK + kD + "fov_center: [ 320., 240. ]\n",
                "fov_radius: missing (fov_center and fov_radius go together)"},
        BadFile{"bad_rms", kHeader + kK + kD + "rms: fast\n", "rms: expected a number"},
        // Found by fuzzing (corpus/calibration_yaml/cols_beyond_data.xml): OpenCV allocated rows x cols
        // first.
        BadFile{"cols_beyond_data",
                kHeader + kK + matrix("distortion_coefficients", 1, 2000000000, "0., 0., 0., 0."),
                "distortion_coefficients: rows and cols do not match the data's 4 values"},
        BadFile{"bad_views", kHeader + kK + kD + "views: -3\n", "views: expected a non-negative integer"}),
    [](const auto& paramInfo) { return std::string(paramInfo.param.name); });

TEST(CameraFile, MissingFileIsNamed) {
  auto m = loadCameraModel("/nonexistent/cam.yml");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.message(), "/nonexistent/cam.yml: no such file");
}

TEST(CameraFile, DirectoryIsNotACalibration) {
  const auto dir = scratchDir("dir");
  auto m = loadCameraModel(dir);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.message(), dir.string() + ": no such file");
}

TEST(CameraFile, GarbageIsOneLineNamingTheFile) {
  const auto dir = scratchDir("garbage");
  writeText(dir / "cam.yml", "this is: [not closed\n");
  auto m = loadCameraModel(dir / "cam.yml");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.message().rfind((dir / "cam.yml").string() + ": not a valid OpenCV FileStorage file (", 0), 0U)
      << m.message();
  EXPECT_EQ(m.message().find('\n'), std::string::npos);
}

// Found by fuzzing (corpus/calibration_yaml/length_error.yml): OpenCV's YAML parser threw
// std::length_error, not a cv::Exception, out of FileStorage::open.
TEST(CameraFile, AParserExceptionThatIsNotOpenCvsIsOneLine) {
  const auto dir = scratchDir("length_error");
  writeText(
      dir / "cam.yml",
      std::string(
          "%YAML:1.0\n-- cols: 3\n   :tdd \n   daix\n   rows: 1\n\xe5  cols: 540. 0. 0. 1.</data><: 12\n"));
  auto m = loadCameraModel(dir / "cam.yml");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.message(), (dir / "cam.yml").string() + ": not a valid OpenCV FileStorage file");
}

// Found by fuzzing (corpus/calibration_yaml/top_level_not_a_map.yml): FileStorage's
// operator[] on a top-level sequence threw out of loadCameraModel.
TEST(CameraFile, ATopLevelSequenceIsOneLine) {
  const auto dir = scratchDir("top_sequence");
  writeText(dir / "cam.yml", "%YAML:1.0\n---\n- 1\n- 2\n");
  auto m = loadCameraModel(dir / "cam.yml");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.message(),
            (dir / "cam.yml").string() + ": expected keys at the top level (camera_matrix, ...)");
}

// docs/OUTPUTS.md: missing parent folders are created; a parent that is a file
// fails, naming it, with no partial file left.
TEST(CameraFile, SaveCreatesMissingFoldersAndFailsUnderAFileWithoutPartialFile) {
  const auto dir = scratchDir("save");
  ASSERT_TRUE(saveCameraModel(endoscope(k5), dir / "a" / "b" / "cam.yml").ok());
  EXPECT_TRUE(fs::exists(dir / "a" / "b" / "cam.yml"));
  writeText(dir / "file", "x");
  auto s = saveCameraModel(endoscope(k5), dir / "file" / "cam.yml");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), (dir / "file").string() + ": cannot create the folder (Not a directory)");
  int entries = 0;  // "a" and "file": no temporary left beside them
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 2);
}

}  // namespace
}  // namespace ts::camera
