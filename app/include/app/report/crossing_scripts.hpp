#pragma once
// Seeded random two-tool crossing scripts (issue 14 §1's trust targets): one
// tool's shaft sweeps across the other's strip marker, so the marker is cut,
// hidden and uncovered again while both tools move, open their jaws and the
// organs breathe behind them. A pure function of the seed: the same seed gives
// the same script on every machine (std::mt19937 and own uniform mapping).
//
// Construction, at the crossing time tc (camera frame, mm):
//  - the back tool's strip centre B on the ray of a pixel uniform (by area) in the
//    disc of centreFrac x the FOV radius, at depth backDepth;
//  - the front tool's tip nearer by depthGap; its shaft passes over B's image aheadMm
//    along the shaft from its tip (its own strip and jaws are on the tip's side), capped
//    so that the front tip stays in view;
//  - the shafts' image directions differ by the crossing angle (either sign), each
//    shaft tilted from its view ray by tilt, rising towards the lens; the entries
//    (trocars, fixed: the shafts pivot there) lie where the shafts meet the plane z = 0;
//  - the front tip sweeps across its own shaft between t = 0, tc and the end, far
//    enough that the shaft clears the marker on both sides (sweepClear); the back tip
//    drifts by up to driftMm; both depths drift by up to depthDriftMm, kept in 30-100 mm;
//  - which tool is in front (the grasper or the scissors) is the seed's coin flip, so
//    over a set of scripts each tool hides the other.
#include <cstdint>
#include <string>
#include <vector>

#include "app/camera/camera_model.hpp"
#include "app/sim/motion_script.hpp"
#include "app/vision/tool_spec.hpp"

namespace ts::report {

struct Range {
  double lo = 0, hi = 0;
};

// Ranges the generator draws from, uniform unless stated; defaults in brackets.
struct CrossingRanges {
  double durationS = 2.0;  // [2] at fps [30]
  double fps = 30;
  Range crossingTimeFrac{0.35, 0.65};  // tc / duration
  Range backDepthMm{38, 100};          // the hidden marker's depth at tc
  Range depthGapMm{8, 30};             // front tip nearer than it (front tip kept >= 30 mm)
  double minFrontDepthMm = 30;
  Range crossingAngleDeg{20, 160};  // between the two shafts' images at tc
  Range tiltDeg{45, 75};            // shaft from the view ray
  Range aheadMm{4, 20};             // along the front shaft, its tip to where it covers B
  double frontInFovFrac = 0.45;     // aheadMm capped: the front tip's image within this x FOV radius of B's
  // The front tip's travel on each side of tc, in the two shafts' half-breadths at tc
  // summed (1: the front shaft's edge just reaches the marker's far edge).
  Range sweepClear{1.2, 2.0};
  double driftMm = 8;       // the back tip's travel on each side of tc (any direction)
  double depthDriftMm = 8;  // both tips' depth change on each side of tc, +-
  Range jawDeg{0, 45};      // per tool, at t = 0, tc, end
  Range breathingMm{0, 3};
  double centreFrac = 0.35;  // B's pixel within this fraction of the FOV radius of its centre
};

struct CrossingScript {
  std::uint32_t seed = 0;
  sim::MotionScript script;
  std::vector<vision::ToolSpec> tools;  // grasper (blue), scissors (green): the tools.toml
  int frontTool = 0;                    // index into tools: the occluder at tc
  double crossingTimeS = 0;
  double crossingAngleDeg = 0;  // measured on the images of the two shafts at tc
  double frontDepthMm = 0, backDepthMm = 0;
};

// The two tools: grasper hue 200-250°, scissors 90-150°, saturation >= 0.5, value
// >= 0.12, 5 mm shafts, 2 mm strips.
std::vector<vision::ToolSpec> crossingTools();

// The script for `seed` seen by `camera` (640x480 in the report: camera::defaultCamera).
CrossingScript crossingScript(std::uint32_t seed, const camera::CameraModel& camera,
                              const CrossingRanges& ranges = {});

}  // namespace ts::report
