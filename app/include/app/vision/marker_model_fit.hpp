#pragma once
// Analysis by synthesis for one marker measurement (issue 14 §1): the strip
// band (a cylinder segment of the tool's diameter and the marker's width) is
// projected at a pose (its camera-facing surface, as quads) and compared with
// the blob's pixels. One score judges every measurement the same way:
// a pose at the wrong depth or tilt does not cover the blob (explained < 1), a
// blob cut by an occluder does not fill the model (coverage < 1).
#include <Eigen/Core>

#include "app/camera/camera_model.hpp"
#include "app/vision/blob.hpp"
#include "app/vision/tool_spec.hpp"

namespace ts::vision {

struct MarkerModelFit {
  double coverage = 0;   // fraction of the model's pixels (eroded by tolerancePx) that are blob pixels
  double explained = 0;  // fraction of the blob's pixels inside the model (dilated by tolerancePx)
  bool tipInBlob =
      false;  // the strip centre's image within the shaft's image radius (+ tolerancePx) of the blob
  [[nodiscard]] double score() const { return tipInBlob ? coverage * explained : 0.0; }
};

struct MarkerModelFitParams {
  int rimPoints = 48;        // steps around the shaft
  int bandSteps = 4;         // steps across the strip's width
  double tolerancePx = 1.5;  // the blob loses its mixed edge pixels to the colour test and the opening
};

MarkerModelFit fitMarkerModel(const Blob& blob, const Eigen::Vector3d& positionMm,
                              const Eigen::Vector3d& axis, const ToolSpec& spec,
                              const camera::CameraModel& camera, const MarkerModelFitParams& params = {});

}  // namespace ts::vision
