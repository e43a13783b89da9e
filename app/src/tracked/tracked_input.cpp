#include "app/tracked/tracked_input.hpp"

#include <string>

namespace ts::tracked {

interaction::FrameInput trackedFrameInput(const std::vector<vision::ToolState>& states,
                                          const std::vector<vision::ToolSpec>& tools,
                                          const camera::CameraModel& camera, double tS,
                                          std::int64_t frameIndex, const interaction::SwitchState& buttons) {
  interaction::FrameInput in;
  in.tS = tS;
  in.frameIndex = frameIndex;
  in.buttons = buttons;
  for (const vision::ToolState& s : states) {
    interaction::ToolSample t;
    t.name = s.tool;
    if (s.toolIndex >= 0 && static_cast<std::size_t>(s.toolIndex) < tools.size())
      t.role = std::string(vision::roleName(tools[static_cast<std::size_t>(s.toolIndex)].role));
    t.trusted = s.trusted();
    t.tipPx = s.pixel;
    t.tipMm = s.positionMm;
    if (t.trusted && s.axis.squaredNorm() > 0.5) {
      const Eigen::Vector2d d = camera.project(s.positionMm + kShaftDirectionProbeMm * s.axis) - s.pixel;
      if (d.norm() > 1e-6) t.shaftDirPx = d.normalized();
      t.shaftPxPerMm =
          (camera.project(s.positionMm - kShaftScaleProbeMm * s.axis) - s.pixel).norm() / kShaftScaleProbeMm;
    }
    in.tools.push_back(t);
  }
  return in;
}

}  // namespace ts::tracked
