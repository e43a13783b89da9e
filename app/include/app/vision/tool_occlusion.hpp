#pragma once
// Occlusion between tracked tools, judged on the image of the other tool's shaft at its last
// state: a cylinder of its diameter along its axis (issue 14 §1).
#include <Eigen/Core>

#include "app/camera/camera_model.hpp"
#include "app/vision/tool_spec.hpp"
#include "app/vision/tool_state.hpp"

namespace ts::vision {

// The part of a shaft that is tested: from tipMm before its strip centre (the jaws) to lengthMm
// behind it (towards the entry), sampled every stepMm.
struct ShaftExtent {
  double tipMm = 12;
  double lengthMm = 150;
  double stepMm = 2;
};

// The fraction of this tool's shaft outline, over `along` behind its strip (from the strip's
// near boundary towards the entry), that is observable at a measured pose (strip centre
// positionMm, unit axis): both sides inside the frame and clear of the image of `other`'s
// shaft where it is nearer than this one. A shaft whose outline is hidden on one side all along
// (the other tool lying along it, in front) has no observed breadth: a strip cut along its
// length then looks like a whole one further away (thesis eq. 2 reads depth from breadth).
double observedOutlineFraction(const Eigen::Vector3d& positionMm, const Eigen::Vector3d& axis,
                               const ToolSpec& spec, const ShaftExtent& along, const ToolState& other,
                               const ToolSpec& otherSpec, const ShaftExtent& otherExtent, double marginPx,
                               const camera::CameraModel& camera);

}  // namespace ts::vision
