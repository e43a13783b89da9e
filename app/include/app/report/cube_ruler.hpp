#pragma once
// `toolsight report cube`: thesis table 3.4 (§3.5.4) in the simulated endoscope.
// A 30 mm virtual cube is carried with the tracked tool onto a ruler at depths
// 50-100 mm and the ruler is read under the cube's far edges.
//
// Protocol, one scripted run per depth Z (docs/CUBE.md, "Measurement"):
//  - the scene: an L of two white rulers with millimetre ticks in the plane z = Z
//    over the abdomen; the x ruler's graduated edge at y = -side/2, the y ruler's at
//    x = -side/2, so that the far face of a cube centred at (0, 0, Z - side/2) lies
//    in the corner they frame;
//  - the cube (side set to 30 mm, unrotated, as the thesis's experimenter did) starts
//    `bringMm` short of that pose. The grasper's tip rests on the cube's far face, on
//    the viewing ray through its centre: no point is within the 3D grab radius, so
//    the centre is hovered through the image radius (its pixel is the tip's);
//  - button 1 is pressed, the tool carries the cube `bringMm` onto the ruler (the
//    tip ends in the rulers' plane), holds, and releases the button;
//  - every frame goes through the real ToolTracker and CubeGrab (the viewer's path);
//  - reading: the released cube's far corners 4, 5, 7 projected through the camera
//    model (what the viewer draws), their pixels' rays met with the ruler's plane;
//    length x = reading(5) - reading(4) on the x ruler, y = reading(7) - reading(4).
// With the far face exactly in the ruler's plane both read the side; a depth error
// e of the tracked tip reads side·Z / (Z + e) (thesis §3.5.3: u = f·x / z).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "app/camera/camera_model.hpp"
#include "app/sim/motion_script.hpp"
#include "core/result.hpp"
#include "engine/context_fwd.hpp"

namespace ts::report {

// The target: the cube's side matches 30 mm of ruler within this at every depth.
constexpr double kCubeRulerToleranceMm = 0.2;

struct CubeRulerOptions {
  std::vector<int> depthsMm{50, 60, 70, 80, 90, 100};  // the rulers' plane (thesis: 50-100 mm)
  double cubeSideMm = 30;                              // thesis: "set to 30 mm"
  Eigen::Vector3d bringMm{0, -6, 10};                  // how far the tool carries the cube onto the ruler
  int width = 640, height = 480;                       // frame size; camera::defaultCamera(width, height)
  double fps = 30;
  double noiseSigma = 2.0;  // sensor noise, levels of 255
  int subpixelPasses = 4;   // renders per frame at rotated-grid offsets (sim::SceneOptions)
  bool jaws = false;        // the jaw blades (false: the tool as the tracking protocol sees it)
  std::uint32_t seed = 21;  // noise and tissue; depth k uses seed + k

  // Two depths (50, 100 mm), the full frame: about a third of the work.
  [[nodiscard]] static CubeRulerOptions quick();
};

// The script's timeline, s: hold on the cube, press, carry, hold on the ruler, release.
struct CubeRulerTimeline {
  double pressS = 0.4;      // button 1 goes down (the tracker has acquired the tip)
  double carryFromS = 0.5;  // the tip starts towards the ruler
  double carryToS = 1.3;    // and arrives in the rulers' plane
  double releaseS = 1.7;    // button 1 comes up
  double endS = 1.8;
};

// The geometry of one depth's run, in the camera frame (mm).
struct CubeRulerLayout {
  double depthMm = 0;  // the rulers' front face
  double sideMm = 30;
  Eigen::Vector3d placedCentre;  // where the cube belongs: its far face in the rulers' plane
  Eigen::Vector3d startCentre;   // where it starts: placedCentre - bringMm
  Eigen::Vector3d grabTip;       // the tip on the start cube's far face, on the ray through its centre
  Eigen::Vector3d placeTip;      // grabTip + bringMm: in the rulers' plane
  Eigen::Vector3d trocar;        // the shaft's entry (fixed during the run)
  double rulerZeroXMm = 0;       // camera x of the x ruler's 0 mark
  double rulerZeroYMm = 0;       // camera y of the y ruler's 0 mark
};

CubeRulerLayout cubeRulerLayout(const CubeRulerOptions& options, int depthMm);
// The two rulers and their ticks as simulator props (white bodies 1.5 mm thick, dark ticks on the face).
std::vector<sim::Prop> rulerProps(const CubeRulerLayout& layout);
sim::MotionScript cubeRulerScript(const CubeRulerOptions& options, const CubeRulerLayout& layout,
                                  std::uint32_t seed);

// The ruler's reading (camera x for axis 0, y for axis 1, minus that ruler's zero) under a point
// as drawn: projected through `camera`, its pixel's viewing ray met with the plane z = layout.depthMm.
double rulerReading(const camera::CameraModel& camera, const CubeRulerLayout& layout,
                    const Eigen::Vector3d& pointMm, int axis);

struct CubeRulerRow {
  int depthMm = 0;
  bool grabbedCentre = false;           // cube_grabbed on the centre at the press
  std::string releaseReason;            // cube_released's reason ("button_released" when all went well)
  double farFaceDepthMm = 0;            // the released cube's far face (its centre's z + side/2)
  Eigen::Vector3d tipErrorMm{0, 0, 0};  // tracker state - truth on the last frame held
  double lengthXMm = 0, lengthYMm = 0;  // ruler under the far edges 4-5 and 4-7
  [[nodiscard]] bool placed() const { return grabbedCentre && releaseReason == "button_released"; }
  [[nodiscard]] bool withinTolerance(double sideMm) const;
};

// Thesis table 3.4 (copied from the text): depth, measured length x, y (mm).
struct ThesisCubeRow {
  int depthMm;
  double lengthXMm, lengthYMm;
};
const std::array<ThesisCubeRow, 6>& thesisTable34();

struct CubeRulerReport {
  CubeRulerOptions options;
  std::vector<CubeRulerRow> rows;
};

// One depth's run (seed: noise and tissue).
Result<CubeRulerRow> runCubeRulerDepth(const gfx::Context& ctx, const CubeRulerOptions& options, int depthMm,
                                       std::uint32_t seed);
Result<CubeRulerReport> runCubeRulerReport(const gfx::Context& ctx, const CubeRulerOptions& options);

// The table for stdout, beside the thesis's; and DIR/cube_ruler.csv (written whole or not at all).
std::string formatCubeRulerReport(const CubeRulerReport& report);
Status writeCubeRulerCsv(const CubeRulerReport& report, const std::filesystem::path& dir);

}  // namespace ts::report
