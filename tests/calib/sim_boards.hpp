#pragma once
// Calibration boards as engine-simulator props (app/sim Prop) and one frame of
// them rendered by sim::Simulator, for the calibration tests on simulator images.
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "app/calib/board.hpp"
#include "app/camera/camera_file.hpp"
#include "app/camera/camera_model.hpp"
#include "app/sim/motion_script.hpp"
#include "board_renderer.hpp"
#include "core/result.hpp"
#include "engine/context.hpp"

namespace ts::calib::testing {

// A white plate (a box whose front face is the board plane z = 0) with the
// board's black squares or dots on it. Squares are boxes `squareThicknessMm`
// thick (0: flat, no side walls, the default: 0.2 mm walls added 0.05 px rms of
// view-dependent parallax to the corners); dots are flat discs. Every feature is
// raised `liftMm` off the plate (board z = -liftMm, towards a camera the board
// faces), so the depth test keeps it in front.
inline constexpr double kFeatureLiftMm = 0.05;  // D32 depth resolves ~0.003 mm at 200 mm
std::vector<sim::Prop> boardProps(const BoardSpec& spec, const BoardPose& pose,
                                  double squareThicknessMm = 0.0, double liftMm = kFeatureLiftMm);
// The board points where boardProps draws them: boardPoints() at z = -liftMm.
std::vector<cv::Point3f> liftedBoardPoints(const BoardSpec& spec, double liftMm = kFeatureLiftMm);

// A white plate filling the view at `depthMm` (the thesis's white background).
sim::Prop whiteBackground(double depthMm);

// The truth camera as the simulator's intrinsics; `fov`: the scope's disc (none: the
// simulator's default, here a rectangular camera via fov_radius = 2).
camera::CameraModel simCamera(const camera::CameraModel& truth,
                              std::optional<camera::FovCircle> fov = std::nullopt);

// One frame (noise sigma 2, vignetting, inverse-square light of unit intensity at
// `lightMm`) of `props` seen by `camera`.
Result<cv::Mat> renderProps(const gfx::Context& ctx, const camera::CameraModel& camera,
                            std::vector<sim::Prop> props, double lightMm, std::uint32_t seed);

}  // namespace ts::calib::testing
