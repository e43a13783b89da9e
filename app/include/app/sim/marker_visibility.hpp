#pragma once
// Ground truth for how much of a tool's strip marker the camera sees (issue 14 §1:
// truth.csv's visible_fraction): the strip's camera-facing surface, weighted by its
// image area, inside the FOV circle and not hidden by another tool's shaft or by
// any tool's jaw blades (the tool's own included). Ray cast on the CPU against the
// tools' analytic shapes (shaft: a cylinder; blade: a cylinder of the blade's width);
// the organs lie behind the tools and are not occluders.
#include <vector>

#include "app/camera/camera_model.hpp"
#include "app/sim/motion_script.hpp"
#include "app/sim/scene_meshes.hpp"
#include "app/vision/tool_spec.hpp"

namespace ts::sim {

struct MarkerVisibilityParams {
  int aroundSteps = 72;  // samples around the shaft
  int acrossSteps = 6;   // samples across the strip's width
};

// poses[i] is tool specs[i]'s pose; `jaws` as SceneOptions::jaws. 0 when the strip faces away or is behind
// the lens.
double markerVisibleFraction(const camera::CameraModel& camera, const std::vector<vision::ToolSpec>& specs,
                             const std::vector<Keyframe>& poses, std::size_t tool, bool jaws,
                             const ToolGeometry& geometry = {}, const MarkerVisibilityParams& params = {});

}  // namespace ts::sim
