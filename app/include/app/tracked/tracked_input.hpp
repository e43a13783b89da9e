#pragma once
// The state machines' FrameInput from the tracker's states of one frame: role
// from the tools file, trust, tip, and for trusted tools with a shaft axis its
// image direction and scale. The one conversion, used by the viewer and by the
// reports that run the menus on tracked simulator frames.
#include <cstdint>
#include <vector>

#include "app/camera/camera_model.hpp"
#include "app/interaction/frame_input.hpp"
#include "app/vision/tool_spec.hpp"
#include "app/vision/tool_state.hpp"

namespace ts::tracked {

// The shaft's image direction: from the tip to the point this far up the axis.
inline constexpr double kShaftDirectionProbeMm = 20.0;
// Its scale, px per mm, over the jaws: the point this far ahead of the strip (the gesture classifier's).
inline constexpr double kShaftScaleProbeMm = 13.0;

interaction::FrameInput trackedFrameInput(const std::vector<vision::ToolState>& states,
                                          const std::vector<vision::ToolSpec>& tools,
                                          const camera::CameraModel& camera, double tS,
                                          std::int64_t frameIndex, const interaction::SwitchState& buttons);

}  // namespace ts::tracked
