#pragma once
// Per-frame detection + measurement and, over time, one constant-velocity
// Kalman filter per tool with innovation gating, visible/lost hysteresis, a
// search window around the prediction and full-frame re-acquisition.
#include <Eigen/Core>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "app/camera/camera_model.hpp"
#include "app/vision/blob_detector.hpp"
#include "app/vision/colour_classifier.hpp"
#include "app/vision/tool_spec.hpp"
#include "app/vision/tool_state.hpp"

namespace ts::vision {

struct TrackerConfig {
  int minArea = 12;             // px, blob area gate
  double maxElongation = 12.0;  // blob shape gate
  double minConfidence = 0.15;  // measurement gate
  int hitsToAcquire = 2;        // consecutive accepted frames before "visible"
  int missesToLose = 2;         // consecutive frames without one before "lost"
  double gateChi2 = 16.27;      // innovation gate, chi-square 3 dof, p = 0.001
  int rejectsToReset = 3;       // consecutive gated-out measurements that restart the filter
  double accelMmPerS2 = 1500;   // process noise: white acceleration
  double roiScale = 2.0;        // window half-size in marker breadths (+ motion margin)
  int roiMinHalfPx = 32;
  double defaultFrameMs = 1000.0 / 30.0;  // dt for the first step / equal timestamps
  // Specular glare on the marker: a blob with at least glareMinPx near-white pixels (every
  // channel >= glareLevel; neither the strip nor the steel is that bright) within
  // glareReach x its breadth (+ 2 px) of its pixels is not measured in that frame. The
  // glare eats the strip's edges: the measurement would be 1-2 mm off, inside what the
  // motion model allows in one frame, so the innovation gate alone cannot catch it.
  int glareLevel = 230;
  int glareMinPx = 3;
  double glareReach = 0.25;
  // Analysis by synthesis (fitMarkerModel): a measurement is accepted only when the strip
  // projected at its pose fills the blob (explained) and the blob fills it (coverage).
  double minExplained = 0.8;  // below: the pose contradicts its own blob (depth, tilt, tip outside)
  double minCoverage = 0.7;   // below: the blob is cut (an occluder, the jaws): flagged Partial
  // A measurement recovered from another start direction after its first solve failed
  // (MarkerMeasurement::retried) is taken only on a whole strip: on a cut one, the other start's
  // edges may be the occluder's (a 4 mm depth error at 75 mm, inside the innovation gate).
  double minRetriedCoverage = 0.95;
  // A measurement outside the innovation gate restarts the track at once when its model score
  // (coverage x explained) reaches this; below, it takes rejectsToReset such frames.
  double restartScore = 0.8;
  // Occlusion by another tracked tool: its shaft (a cylinder from occluderTipMm before its strip,
  // for the jaws, to occluderLengthMm behind it, sampled every occluderStepMm) nearer than the
  // measured marker and within occluderMarginPx of the blob refuses the measurement (Occluded).
  double occluderTipMm = 12;
  double occluderLengthMm = 150;
  double occluderStepMm = 2;
  double occluderMarginPx = 3;
  // Every measurement's covariance is the nominal one (measurementNoise: the accuracy on the
  // analytic renderer, growing with depth) divided by its edge support's share of full support,
  // squared: a solve that stood on few of the edges its scan offered (a hidden shaft, a re-solve
  // on the strip's edges alone) may slide along the axis by several mm while its model still fits
  // the blob. The innovation gate and the update use that covariance: a weakly supported
  // measurement barely moves the track. A video state is trusted (not flagged Uncertain) when
  // the filtered position's standard deviation in z is within maxTrustedSigmaRatio of the
  // nominal one at its depth (tight), or the previous state was trusted, and in both cases this
  // measurement agrees with the prediction at the nominal covariance (inside gateChi2; also the
  // test for a blob a nearer tool touches); a state that (re)started the track on this
  // measurement when it is tight. A live track of a moving marker keeps its trust through weakly
  // supported but agreeing frames; an acquisition or a restart must earn it; a measurement the
  // gate lets in only for its weak support never gives trust. Not in stills: there a state is
  // the measurement alone, and the small markers of the gesture report (breadth ~15 px) often
  // solve on few edges (docs/TRACKING.md, "Crossings").
  double fullEdgeSupport = 0.3;  // MarkerMeasurement::edgeSupport that counts as full support
  double maxTrustedSigmaRatio = 1.5;
  // The evidence behind one measurement, judged the same way for every one: it is strong when
  // the strip model projected at its pose explains the blob and fills it (coverage and explained
  // >= minStrongFit) and either it stood on its edges (edgeSupport >= minStrongEdgeSupport) or no
  // other tool's shaft comes within nearToolBreadths marker breadths of its blob, in front or
  // behind (a neighbouring grey shaft supplies or hides silhouette edges; the solve that
  // stood on the few left is then often 3-15 mm off, while alone it is within 1 mm). Only a strong
  // measurement makes a state trusted; a track (re)started on a strong measurement that is tight is visible
  // at once (hitsToAcquire waits only for the others). Another tool counts for nearToolMemoryFrames after its
  // last accepted measurement (a tool hidden by this one is not tracked, but still there).
  double minStrongFit = 0.9;
  // Strip completeness: a strong measurement's strip width (MarkerMeasurement::stripWidthMm, the
  // strip's extent along the axis at the measured depth and tilt) is within this fraction of the
  // spec. The tilt solve makes it the spec's whenever some tilt can; a depth too far for the
  // strip's width in pixels (a strip cut along its length looks like a whole one further away)
  // leaves it wider.
  double maxStrongStripWidthError = 0.05;
  double minStrongEdgeSupport = 0.15;
  double nearToolBreadths = 0.5;
  int nearToolMemoryFrames = 30;
  // A blob touched by a nearer tool (touchedByNearerTool) may start a track only on a strong
  // measurement whose shaft outline, over observedShaftMm behind its strip, is observed
  // (observedOutlineFraction: both sides in the frame and more than outlineMarginBreadths marker
  // breadths from a nearer tool's shaft image) on at least minObservedOutline of its length. A
  // tool lying along the shaft, in front, hides one side of it all along: the breadth, hence the
  // depth, is then read off the other tool's edge (a cut strip looks like a whole one further
  // away); a tool crossing it leaves the outline clear beyond the crossing.
  double observedShaftMm = 40;
  double outlineMarginBreadths = 0.25;
  double minObservedOutline = 0.5;
  // A (re)started track's velocity prior, standard deviation per axis: the tools' speed in use.
  // With a wider prior the second measurement of a track alone sets its position.
  double startSpeedMmPerS = 50;
  // Still images (`track --stills`): every frame measured on its own, no filter, no hysteresis.
  bool stills = false;
};

// Whether `other`'s shaft, where it is nearer than depthMm, comes within config.occluderMarginPx of the blob.
bool touchedByNearerTool(const Blob& blob, double depthMm, const ToolState& other, const ToolSpec& otherSpec,
                         const camera::CameraModel& camera, const TrackerConfig& config);

// Near-white pixels (all channels >= level) within `reach` px (Chebyshev) of the blob's pixels.
int countGlareNear(const cv::Mat& bgr, const Blob& blob, int level, int reach);

class ToolTracker {
 public:
  ToolTracker(camera::CameraModel camera, std::vector<ToolSpec> tools, TrackerConfig config = {});
  ~ToolTracker();
  ToolTracker(const ToolTracker&) = delete;
  ToolTracker& operator=(const ToolTracker&) = delete;

  // One frame (CV_8UC3 BGR, the calibration's size). Returns one state per tool.
  const std::vector<ToolState>& process(const cv::Mat& bgr, std::int64_t frameIndex, double captureTimeMs);
  [[nodiscard]] const std::vector<ToolState>& states() const { return states_; }
  [[nodiscard]] const std::vector<ToolSpec>& tools() const { return tools_; }
  [[nodiscard]] const camera::CameraModel& camera() const { return camera_; }
  // The search window used for tool i in the last frame (full frame when re-acquiring).
  [[nodiscard]] cv::Rect lastWindow(int tool) const;

 private:
  struct Track;
  camera::CameraModel camera_;
  std::vector<ToolSpec> tools_;
  TrackerConfig config_;
  ColourClassifier classifier_;
  BlobDetector detector_;
  std::vector<Track> tracks_;
  std::vector<ToolState> states_;
  std::vector<Blob> blobs_;
};

}  // namespace ts::vision
