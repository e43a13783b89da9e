#pragma once
// `toolsight report gestures` (issue 13 §2, thesis §4.1.2 table 4.1,
// docs/MENUS.md "Gestures"): the tool-gesture classifier trained and
// validated on simulator renders, and the cross detections over a script of
// ordinary two-handed motion.
//  - The generator draws each gesture's 3-D tool poses (depth, position in the
//    FOV, in-plane rotation, shaft tilt, jaw opening, small jitters) from a seed;
//  - every pose is rendered (tissue, noise), tracked by the real ToolTracker
//    (stills: each frame on its own) and its jaw spread measured in the image;
//  - the training set (trainSeed) fits the open/closed jaw threshold (lone tools), the
//    triangle / double triangle split and the image-only scale; the held-out
//    set (testSeed, another seed) gives the confusion matrix;
//  - the ordinary-motion script (two tools from fixed trocars wandering over the
//    FOV, jaws opening and closing) is sampled at ordinarySampleHz and fed to the
//    classifier and, as FrameInput, to GestureMode's cross hold.
#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "app/camera/camera_model.hpp"
#include "app/interaction/tool_gesture.hpp"
#include "app/sim/motion_script.hpp"
#include "app/vision/jaw_spread.hpp"
#include "app/vision/tool_spec.hpp"
#include "core/result.hpp"
#include "engine/context_fwd.hpp"

namespace ts::report {

struct GestureExperimentOptions {
  int width = 320, height = 240;  // frames (the camera: camera::defaultCamera)
  int trainPerGesture = 24;       // renders per gesture (None included) for training
  int testPerGesture = 30;        // and for the held-out set
  std::uint32_t trainSeed = 7;    // poses, noise and tissue of the training set
  std::uint32_t testSeed = 1013;  // of the held-out set (must differ from trainSeed)
  double ordinaryMinutes = 10;    // length of the ordinary-motion script
  double ordinarySampleHz = 2;    // its frames rendered and classified per second
  double noiseSigma = 2.0;        // sensor noise, levels of 255
  interaction::ToolGestureParams classifier;
  vision::JawSpreadParams jaw;
  // Fewer renders for tests and --quick.
  static GestureExperimentOptions quick();
};

// The two tools' poses for one sample; a tool not in the gesture is retracted behind the lens.
struct GesturePose {
  interaction::ToolGesture truth = interaction::ToolGesture::None;
  sim::Keyframe grasper, scissors;
};

// The generator's ranges (3-D, camera frame, mm). The pair gestures are built around a
// meeting point C on both shafts, at `along` mm from the strip centre towards the entry.
struct GesturePoseRanges {
  double minDepthMm = 65, maxDepthMm = 95;   // of C (pair gestures) or the tip (single tool)
  double centreOffsetFrac = 0.15;            // C within this fraction of the FOV radius of its centre
  double singleTipFrac = 0.45;               // a single tool's tip within this fraction of the radius
  double minTiltDeg = 50, maxTiltDeg = 80;   // shaft from the view ray
  double minPairDeg = 50, maxPairDeg = 110;  // angle between the two shafts' image directions
  double openJawMinDeg = 25, openJawMaxDeg = 60;
  double closedJawMaxDeg = 5;
  double crossAlongMinMm = 16, crossAlongMaxMm = 24;  // cross: C this far behind both strips
  double doubleAheadMinMm = 6,
         doubleAheadMaxMm = 8.5;       // double triangle: C over the jaws, clear of the strips
  double triangleJitterMm = 1.0;       // triangle: jaw ends within this of C
  double pairDepthGapMm = 5.5;         // the shafts pass one over the other at C
  double entryDistanceMm = 160;        // trocar from the tip
  double minNoneJawGapBreadths = 3.5;  // None: jaw ends at least this far apart in the image
  double fovMarginFrac = 0.9;          // strips and jaw ends within this fraction of the radius
};

// `count` poses of gesture `g`, drawn with `rng`, all with both (or the one) tools' strips
// and jaw ends inside the FOV; the None poses' tools neither cross nor meet in the image.
std::vector<GesturePose> generateGesturePoses(interaction::ToolGesture g, int count,
                                              const camera::CameraModel& camera,
                                              const GesturePoseRanges& ranges, std::mt19937& rng);

// The grasper and scissors of the experiment (examples/demo/tools.toml's colours).
std::vector<vision::ToolSpec> gestureTools();

struct ObservedGesture {
  interaction::ToolGesture truth = interaction::ToolGesture::None;
  interaction::ToolObservation grasper, scissors;
  double grasperJawDeg = 0, scissorsJawDeg = 0;       // truth, for the jaw threshold fit
  std::uint32_t grasperFlags = 0, scissorsFlags = 0;  // the tracker's doubts (vision::TrackFlag) when absent
  // Each tool from its strip blob alone (observeStripBlob; pxPerMm the across-shaft scale),
  // whether or not the tracker measured it: the stand-in where it did not.
  std::optional<interaction::ToolObservation> grasperImage, scissorsImage;
};

// What the classifier sees of one tool: the tracked observation, else the image-only one
// with its scale times `alongScale` (learned: fitAlongScale), else absent.
interaction::ToolObservation classifierView(const interaction::ToolObservation& tracked,
                                            const std::optional<interaction::ToolObservation>& image,
                                            double alongScale);

// The median ratio of the tracked along-shaft scale to the image-only across-shaft one over
// the tools both observe; `fallback` when none.
double fitAlongScale(const std::vector<ObservedGesture>& samples, double fallback);

// Render, track and measure every pose (scene seed `seed`).
Result<std::vector<ObservedGesture>> observeGestures(const gfx::Context& ctx,
                                                     const std::vector<GesturePose>& poses,
                                                     const GestureExperimentOptions& options,
                                                     std::uint32_t seed);

using ConfusionMatrix =
    std::array<std::array<int, interaction::kToolGestureCount>, interaction::kToolGestureCount>;

struct GestureReport {
  GestureExperimentOptions options;
  double jawThreshold = 0;      // fitted on the training set
  double alongScale = 0;        // fitted on the training set (fitAlongScale)
  double triangleSplitMm = 0;   // fitted on the training set (ToolGestureParams::doubleTriangleAheadMm)
  int imageOnlyTools = 0;       // held-out tools the classifier saw from their strip blob alone
  ConfusionMatrix confusion{};  // [truth][recognised], held-out set
  int ordinaryFrames = 0;       // classified frames of the ordinary-motion script
  double ordinaryS = 0;
  int ordinaryCrossFrames = 0;       // of them classified "cross"
  int ordinaryCrossActivations = 0;  // GestureMode's 1 s cross holds over the script
  int legacyCrossFrames = 0;         // frames the shaft-geometry test alone (crossPoint) calls a cross
  std::vector<std::string> misses;   // held-out samples recognised wrongly: truth, result, features
  [[nodiscard]] double recognitionPct(interaction::ToolGesture g) const;
};

// Thesis table 4.1, in allToolGestures() order from open graspers (None has no entry).
constexpr std::array<double, 7> kThesisRecognitionPct{100, 100, 90, 100, 80, 50, 0};
constexpr double kTargetRecognitionPct = 95;

Result<GestureReport> runGestureExperiment(const gfx::Context& ctx, const GestureExperimentOptions& options);
std::string formatGestureReport(const GestureReport& report);

}  // namespace ts::report
