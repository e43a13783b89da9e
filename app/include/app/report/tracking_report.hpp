#pragma once
// `toolsight report tracking`: the protocol's results as text tables beside
// thesis table 2.1 and the targets, and as CSV files.
#include <filesystem>
#include <string>

#include "app/report/tracking_protocol.hpp"
#include "core/result.hpp"

namespace ts::report {

// Every table of the report, for stdout.
std::string formatTrackingReport(const TrackingReport& report);

// DIR/tracking_summary.csv (set,depth,n,lost,mean_x..rms_z,thesis_*,target_*),
// DIR/tracking_poses.csv (one row per pose: truth, estimate, error),
// DIR/pixel_scale.csv (depth,n,measured,truth,theory px/mm, mm/px).
// All three are formatted first, then each written whole or not at all (ts::writeFileAtomically).
Status writeTrackingCsv(const TrackingReport& report, const std::filesystem::path& dir);

}  // namespace ts::report
