#pragma once
// The thesis's accuracy protocol (§2.5, table 2.1, figures 2.10-2.13) run in
// the simulated endoscope through the real ToolTracker (issue 3 §4):
//  - grid:      the marker at 9 neighbouring grid points at each depth 30..100 mm;
//  - rods:      the marker resting on 5 rods of different heights on a base plate (fig. 2.11);
//  - distorted: the grid with a wide scope's distortion, k1 = -0.28;
//  - random:    seeded random positions over 80 % of the FOV, the shaft 50-90° from the view ray.
// 640x480, fx = fy = 500 (a 65° scope), sensor noise on. Each pose is rendered
// once and tracked by a fresh ToolTracker over `exposures` frames of it with
// independent noise; the tracker's state after the last one is the estimate.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "app/camera/camera_model.hpp"
#include "app/sim/simulator.hpp"
#include "app/vision/tool_spec.hpp"
#include "core/result.hpp"
#include "engine/context_fwd.hpp"

namespace ts::report {

enum class PoseSet { Grid, Rods, Distorted, Random };
std::string_view poseSetName(PoseSet set);  // "grid", "rods", "distorted", "random"

struct ProtocolOptions {
  bool quick = false;       // fewer depths and poses (tests): see protocolDepths()
  bool jaws = false;        // the jaw blades (false: the tool as the thesis's marker tests saw it)
  double noiseSigma = 2.0;  // sensor noise, levels of 255
  int exposures = 3;        // frames per pose (the tracker needs 2 to acquire)
  int randomPoses = 64;     // poses of the random set (quick: 8)
  std::uint32_t seed = 21;  // noise, tissue and the random set
  // Renders of the 3 x 3 supersampled frame at rotated-grid offsets (sim::SceneOptions).
  // One render draws a near-vertical edge up to 1/6 px off its line (coverage in
  // steps of 1/3), which alone put the 78 mm rod 0.59 mm off in z; four: 1/24 px.
  int subpixelPasses = 4;
};

struct ProtocolPose {
  PoseSet set = PoseSet::Grid;
  int depthBin = 0;              // the row it counts in: nominal depth, mm (rods: the marker's depth rounded)
  Eigen::Vector3d tip{0, 0, 0};  // strip centre on the axis, camera frame, mm
  Eigen::Vector3d entry{0, 0, 0};  // the shaft runs towards it
  int rod = -1;                    // rods: index into rodLayout()
};

// Thesis fig. 2.11: rods of 10 mm diameter standing on a base plate perpendicular to the view.
struct Rod {
  double heightMm = 0;
  Eigen::Vector2d xyMm{0, 0};  // axis position on the plate, camera x, y
};
constexpr double kRodPlateDepthMm = 110;  // the base plate's top face
constexpr double kRodDiameterMm = 10;
const std::vector<Rod>& rodLayout();

struct PoseResult {
  ProtocolPose pose;
  sim::ToolTruth truth;  // the simulator's ground truth for the rendered pose
  bool tracked = false;  // the tracker's state is visible after the last exposure
  Eigen::Vector3d estimateMm{0, 0, 0};
  Eigen::Vector2d pixel{0, 0};
  double breadthPx = 0;
  [[nodiscard]] Eigen::Vector3d error() const { return estimateMm - truth.positionMm; }
};

struct DepthRow {
  int depth = 0;
  int n = 0, lost = 0;                          // tracked / not tracked poses
  Eigen::Vector3d mean{0, 0, 0}, rms{0, 0, 0};  // of the error (estimate - truth), mm, over the tracked
};

// Thesis table 2.1 (copied from the text): actual z, calculated z, z, x, y error (mm).
struct ThesisRow {
  int depth;
  double calculatedZ, errorZ, errorX, errorY;
};
const std::array<ThesisRow, 8>& thesisTable21();

// The targets at every depth 30-100 mm.
constexpr double kTargetRmsZ = 0.5;
constexpr double kTargetRmsXY = 0.25;

// Figures 2.12/2.13: the pixel -> mm factor against depth.
struct PixelScaleRow {
  int depth = 0;
  int n = 0;                   // tracked grid poses at this depth
  double measuredPxPerMm = 0;  // mean tracker breadth px / diameter mm
  double truthPxPerMm = 0;     // mean truth silhouette breadth px / diameter mm
  double theoryPxPerMm = 0;    // f / Z (thesis eq. 1-2)
};

struct SetReport {
  PoseSet set = PoseSet::Grid;
  std::string title;
  camera::CameraModel camera;
  std::vector<PoseResult> poses;
  std::vector<DepthRow> rows;
};

struct TrackingReport {
  ProtocolOptions options;
  vision::ToolSpec tool;
  std::vector<SetReport> sets;  // grid, rods, distorted, random
  std::vector<PixelScaleRow> pixelScale;
};

// The protocol's camera: 640x480, fx = fy = 500, centred; with k1 = -0.28 when `distorted`.
camera::CameraModel protocolCamera(bool distorted);
// The blue grasper of tools.toml's example (5 mm shaft, 2 mm strip).
vision::ToolSpec protocolTool();
// Depths of the grid (30..100 step 10; quick: 30, 60, 100) and the distorted set (quick: 50, 100).
std::vector<int> protocolDepths(PoseSet set, bool quick);

// Poses. Grid: 3x3 at spacing min(10 mm, 0.2·Z), shaft towards (-1, -0.6, -0.5)
// (67° from the view ray). Rods: resting on each rod's top face, the shaft running
// outwards and up. Random: the tip's pixel uniform over the disc of 80 % of the FOV's
// radius (uniform by area), depth uniform in 30-100 mm (rows by the nearest 10 mm), the shaft at a
// uniform 50-90° from the view ray, pointing back towards the lens side, any azimuth.
std::vector<ProtocolPose> gridPoses(PoseSet set, const std::vector<int>& depths);
std::vector<ProtocolPose> rodPoses();
std::vector<ProtocolPose> randomPoses(const camera::CameraModel& camera, int count, std::uint32_t seed);

// Renders and tracks `poses` (all of one set) in one simulator.
Result<std::vector<PoseResult>> trackPoses(const gfx::Context& ctx, const camera::CameraModel& camera,
                                           const std::vector<ProtocolPose>& poses,
                                           const ProtocolOptions& options);
// Only the poses `only` (indices into `poses`) of that run, each at its own place in
// the script with its own frame numbers: the same render, noise and estimate as in
// trackPoses of all `poses` (the tests' traced poses without the rest of their set).
Result<std::vector<PoseResult>> trackPosesOf(const gfx::Context& ctx, const camera::CameraModel& camera,
                                             const std::vector<ProtocolPose>& poses,
                                             const std::vector<std::size_t>& only,
                                             const ProtocolOptions& options);

// Per depth bin, ascending.
std::vector<DepthRow> summarise(const std::vector<PoseResult>& poses);
std::vector<PixelScaleRow> pixelScale(const std::vector<PoseResult>& gridPoses, const vision::ToolSpec& tool,
                                      const camera::CameraModel& camera);

// The whole report (every set).
Result<TrackingReport> runTrackingReport(const gfx::Context& ctx, const ProtocolOptions& options);

}  // namespace ts::report
