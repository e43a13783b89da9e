#pragma once
// A tool's gesture features from its strip blob and the grey shaft alone, for a
// frame where the tracker's 3-D measurement is refused (docs/MENUS.md
// "Gestures"): the strip is seen, so the tool is in view, but the silhouette
// fit failed (the shaft over a tissue border, a strip too small, one partly
// hidden by the other tool's jaws). Without the 3-D axis the along-shaft scale
// is the across-shaft one (the blob's length over the shaft diameter) times a
// factor learned on the training set from the tools the tracker did measure.
#include <opencv2/core/mat.hpp>
#include <optional>

#include "app/camera/camera_model.hpp"
#include "app/interaction/tool_gesture.hpp"
#include "app/vision/blob_detector.hpp"
#include "app/vision/jaw_spread.hpp"
#include "app/vision/tool_spec.hpp"

namespace ts::report {

struct StripBlobParams {
  int minArea = 12;  // blob pixels (vision::TrackerConfig::minArea)
  // Which way the shaft runs: the side with steel from sideNear to sideFar blob lengths
  // from the strip (the jaws end 2.6 diameters ahead, the shaft goes on to the entry;
  // samples outside the FOV count for the shaft, which leaves the view, the jaws do not).
  double sideNear = 3.0, sideFar = 5.0;
  // The axis refined through the middles of the steel across the shaft, at stations
  // from refineNear to refineFar blob lengths behind the strip, refineStep apart.
  double refineNear = 1.0, refineFar = 5.0, refineStep = 0.5;
  double maxCrossReach = 1.0;  // a side's steel is looked for up to this many blob lengths from the axis
  double maxGapPx = 1.5;       // a non-steel run this long ends a side
  int minStations = 3;         // fewer stations with steel on both sides: the blob's axis is kept
};

// The observation from the largest blob of `spec`'s colour inside the FOV, or nothing
// without one. pxPerMm is the across-shaft scale (blob length / diameter), to be
// multiplied by the learned along-shaft factor; imageOnly is set.
std::optional<interaction::ToolObservation> observeStripBlob(const cv::Mat& bgr, const vision::ToolSpec& spec,
                                                             const camera::CameraModel& camera,
                                                             const vision::JawSpreadParams& jaw,
                                                             const StripBlobParams& params = {});

}  // namespace ts::report
