// The thesis's calibration (§2.2) on rendered dot grids facing the scope at the
// depths of figure 2.12 (30..100 mm), compared with the truth and with OpenCV's
// calibration of the same images.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "app/calib/thesis_calibration.hpp"
#include "synthetic_views.hpp"

namespace ts::calib {
namespace {

using testing::truthCamera;
using testing::truthRenderer;

// The thesis's grid: dots 5 mm apart (6x4), radius 1.5 mm.
BoardSpec thesisGrid() { return {PatternKind::Circles, 6, 4, 5.0, 0.3}; }

struct ThesisData {
  CalibrationViews views{thesisGrid()};
  std::vector<double> depths;
  camera::FovCircle fov{};
};

// Grid centre on the optical axis at depth z, tilted a few degrees as a hand-held
// grid would be. The scope's disc is centred on the principal point (the
// thesis's assumption; a real scope's may be off by a few pixels).
ThesisData renderThesisViews() {
  ThesisData d;
  const camera::CameraModel cam = truthCamera();
  d.fov = camera::FovCircle{cam.cx, cam.cy, 300.0};
  const double tilts[][2] = {{6, -4}, {-5, 5}, {4, 6}, {-6, -3}, {5, -5}, {-4, 4}, {6, 3}, {-5, -6}};
  int i = 0;
  for (double z = 30; z <= 100; z += 10, ++i) {
    const auto pose =
        testing::poseLookingAt(d.views.board(), cam, cam.cx, cam.cy, z, tilts[i][0], tilts[i][1], 0);
    BoardRenderOptions o = testing::noisyOptions(static_cast<std::uint32_t>(40 + i));
    o.fov = d.fov;
    o.vignetting = 0.3;
    EXPECT_TRUE(d.views
                    .add("z" + std::to_string(static_cast<int>(z)) + ".png",
                         truthRenderer().render(d.views.board(), pose, o))
                    .ok());
    d.depths.push_back(z);
  }
  return d;
}

TEST(ThesisCalibration, ComparedWithTruthAndOpenCv) {
  const ThesisData d = renderThesisViews();
  ASSERT_EQ(d.views.views().size(), 8U) << "skipped " << d.views.skipped().size();
  auto thesis = calibrateThesis(d.views, d.depths);
  ASSERT_TRUE(thesis.ok()) << thesis.message();
  const camera::CameraModel t = truthCamera();
  const camera::CameraModel& m = thesis->model;
  std::cout << "thesis: f " << m.fx << " (" << 100.0 * (m.fx - t.fx) / t.fx << " %), centre (" << m.cx << ", "
            << m.cy << ") error (" << m.cx - t.cx << ", " << m.cy - t.cy << ") px, rms " << m.rms.value_or(-1)
            << " px\n";
  for (const auto& row : thesis->table)
    std::cout << "  z " << row.depthMm << " mm: " << row.spacingPx << " px per " << row.spacingMm << " mm, "
              << row.mmPerPx << " mm/px (truth on axis " << row.depthMm / t.fx << "), f " << row.focalPx
              << '\n';
  EXPECT_TRUE(thesis->centreFromFov);
  // The centre is the disc's centre: as good as the FOV detection.
  EXPECT_NEAR(m.cx, t.cx, 1.0);
  EXPECT_NEAR(m.cy, t.cy, 1.0);
  // f from spacings near the centre: barrel distortion (k1 < 0) shrinks them,
  // so the thesis's f is biased low; within 2 % here.
  EXPECT_NEAR(m.fx, t.fx, 0.02 * t.fx);
  EXPECT_EQ(m.fx, m.fy);
  // No distortion model: its reprojection error is far above OpenCV's.
  ASSERT_EQ(thesis->table.size(), 8U);
  for (const auto& row : thesis->table)
    EXPECT_NEAR(row.mmPerPx, row.depthMm / t.fx, 0.03 * row.depthMm / t.fx);

  auto cvModel = calibrateOpenCv(d.views);
  ASSERT_TRUE(cvModel.ok()) << cvModel.message();
  std::cout << "opencv on the same images: fx " << cvModel->fx << " fy " << cvModel->fy << " cx "
            << cvModel->cx << " cy " << cvModel->cy << " k1 " << cvModel->distortion[0] << " rms "
            << cvModel->rms.value_or(-1) << " px\n";
  EXPECT_LT(cvModel->rms.value(), m.rms.value());
}

TEST(ThesisCalibration, CentreFromAWhiteBackgroundShot) {
  const ThesisData d = renderThesisViews();
  BoardRenderOptions o = testing::noisyOptions(9);
  o.fov = camera::FovCircle{330.6, 241.1, 280.0};  // the disc of this shot, not the grid frames' one
  o.vignetting = 0.3;
  auto r = calibrateThesis(d.views, d.depths, truthRenderer().renderWhite(o));
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_NEAR(r->model.cx, 330.6, 0.1);
  EXPECT_NEAR(r->model.cy, 241.1, 0.1);
  auto none = calibrateThesis(d.views, d.depths, truthRenderer().renderWhite(testing::noisyOptions(9)));
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.message(), "the white-background image shows no circular field of view");
}

TEST(ThesisCalibration, NeedsOneDepthPerImage) {
  const ThesisData d = renderThesisViews();
  auto r = calibrateThesis(d.views, {30, 40, 50});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.message(), "--depths: got 3 depths for 8 images (one per image, in input order)");
  std::vector<double> bad = d.depths;
  bad[2] = 0.0;
  EXPECT_FALSE(calibrateThesis(d.views, bad).ok());
}

TEST(ThesisCalibration, PixelToMmIsInterpolatedLinearly) {
  std::vector<DepthScale> table;
  table.push_back({"a", 30.0, 50.0, 5.0, 0.1, 0.0});
  table.push_back({"b", 50.0, 25.0, 5.0, 0.2, 0.0});
  EXPECT_DOUBLE_EQ(mmPerPixelAt(table, 30.0), 0.1);
  EXPECT_DOUBLE_EQ(mmPerPixelAt(table, 40.0), 0.15);
  EXPECT_DOUBLE_EQ(mmPerPixelAt(table, 50.0), 0.2);
  EXPECT_DOUBLE_EQ(mmPerPixelAt(table, 60.0), 0.25);
}

}  // namespace
}  // namespace ts::calib
