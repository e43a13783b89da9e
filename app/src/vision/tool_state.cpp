#include "app/vision/tool_state.hpp"

#include <array>
#include <utility>

namespace ts::vision {

std::string flagNames(std::uint32_t flags) {
  static constexpr std::array<std::pair<TrackFlag, const char*>, 6> kNames{
      {{TrackFlag::Occluded, "occluded"},
       {TrackFlag::Partial, "partial"},
       {TrackFlag::Glare, "glare"},
       {TrackFlag::Predicted, "predicted"},
       {TrackFlag::Restarted, "restarted"},
       {TrackFlag::Uncertain, "uncertain"}}};
  std::string out;
  for (const auto& [flag, name] : kNames) {
    if ((flags & flagBit(flag)) == 0) continue;
    if (!out.empty()) out += '|';
    out += name;
  }
  return out;
}

}  // namespace ts::vision
