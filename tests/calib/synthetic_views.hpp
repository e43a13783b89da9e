#pragma once
// Synthetic calibration data: the truth camera of issue 3 (640x480, fx = fy = 500,
// cx = 322.3, cy = 237.8, k1 = -0.28, k2 = 0.08) and board poses that cover the
// image, rendered with app/calib's BoardRenderer.
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "app/calib/board.hpp"
#include "app/camera/camera_file.hpp"
#include "board_renderer.hpp"

namespace ts::calib::testing {

camera::CameraModel truthCamera();
// One renderer for the truth camera (its ray table takes a moment), shared by the tests.
const BoardRenderer& truthRenderer();

BoardSpec chessboard9x6();       // 9x6 inner corners, 10 mm squares
BoardSpec dotGrid7x5();          // 7x5 dots, 15 mm pitch, radius 4.5 mm
BoardSpec asymmetricGrid4x11();  // OpenCV's 4x11 asymmetric grid, s = 8 mm

// A pose putting the board's centre on the ray through pixel (u, v) at depth z
// (mm), rotated by rx, ry, rz (degrees, applied x then y then z).
BoardPose poseLookingAt(const BoardSpec& board, const camera::CameraModel& cam, double u, double v, double z,
                        double rxDeg, double ryDeg, double rzDeg);

// 12 poses across the image, tilted up to 30°, scaled so the board is ~1/3 of the image.
std::vector<BoardPose> coveragePoses(const BoardSpec& board, const camera::CameraModel& cam,
                                     double depthScale);

BoardRenderOptions noisyOptions(std::uint32_t seed);

// A fresh empty directory under the build tree for a test's files, unique to
// this process; removed at exit when every test passed.
std::filesystem::path scratchDir(const std::string& name);

}  // namespace ts::calib::testing
