// Runs the table 2.1 protocol in the simulator through the ToolTracker.
#include "app/report/tracking_protocol.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "app/vision/tool_tracker.hpp"
#include "core/progress.hpp"

namespace ts::report {

namespace {

constexpr double kHoldS = 1.0;    // each pose owns one second of the script
constexpr double kSampleS = 0.5;  // and is rendered in the middle of it

sim::MotionScript protocolScript(const camera::CameraModel& camera, const std::vector<ProtocolPose>& poses,
                                 const ProtocolOptions& options, const vision::ToolSpec& tool) {
  sim::MotionScript s;
  s.source = "report tracking";
  s.width = camera.width;
  s.height = camera.height;
  s.fps = 30;
  s.durationS = kHoldS * static_cast<double>(std::max<std::size_t>(1, poses.size()));
  s.scene.noiseSigma = options.noiseSigma;
  s.scene.seed = options.seed;
  s.scene.jaws = options.jaws;
  s.scene.subpixelPasses = options.subpixelPasses;
  sim::ToolTrack track;
  track.name = tool.name;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    sim::Keyframe k;
    k.tip = poses[i].tip;
    k.entry = poses[i].entry;
    k.t = kHoldS * static_cast<double>(i);
    track.keyframes.push_back(k);
    k.t += 0.9 * kHoldS;
    track.keyframes.push_back(k);
  }
  s.tools.push_back(track);
  const bool rods =
      std::any_of(poses.begin(), poses.end(), [](const ProtocolPose& p) { return p.set == PoseSet::Rods; });
  if (rods) {
    // Thesis fig. 2.11: the rods stand on the calibration grid on a bench; no tissue.
    s.scene.tissue = false;
    sim::Prop plate;
    plate.shape = sim::Prop::Shape::Box;
    plate.centre = {0, 0, kRodPlateDepthMm + 2.5};
    plate.size = {300, 300, 5};
    plate.rgb = {0.9, 0.9, 0.88};
    s.props.push_back(plate);
    for (const Rod& r : rodLayout()) {
      sim::Prop rod;
      rod.shape = sim::Prop::Shape::Cylinder;
      rod.centre = {r.xyMm.x(), r.xyMm.y(), kRodPlateDepthMm - 0.5 * r.heightMm};
      rod.size = {kRodDiameterMm, kRodDiameterMm, r.heightMm};
      rod.rgb = {0.85, 0.85, 0.85};
      s.props.push_back(rod);
    }
  }
  return s;
}

}  // namespace

Result<std::vector<PoseResult>> trackPoses(const gfx::Context& ctx, const camera::CameraModel& camera,
                                           const std::vector<ProtocolPose>& poses,
                                           const ProtocolOptions& options) {
  std::vector<std::size_t> all(poses.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return trackPosesOf(ctx, camera, poses, all, options);
}

Result<std::vector<PoseResult>> trackPosesOf(const gfx::Context& ctx, const camera::CameraModel& camera,
                                             const std::vector<ProtocolPose>& poses,
                                             const std::vector<std::size_t>& only,
                                             const ProtocolOptions& options) {
  for (const std::size_t i : only) {
    if (i >= poses.size()) return makeError("report tracking: pose index out of range");
  }
  const vision::ToolSpec tool = protocolTool();
  auto sim = sim::Simulator::create(ctx, protocolScript(camera, poses, options, tool), {tool}, camera);
  if (!sim) return makeError("report tracking: " + sim.message());
  sim::Simulator& s = **sim;
  std::vector<PoseResult> out;
  Progress progress("report tracking: poses", static_cast<std::int64_t>(only.size()));
  for (std::size_t n = 0; n < only.size(); ++n) {
    progress.update(static_cast<std::int64_t>(n));
    const std::size_t i = only[n];
    const double t = kHoldS * static_cast<double>(i) + kSampleS;
    auto radiance = s.renderRadiance(t);
    if (!radiance) return makeError("report tracking: " + radiance.message());
    PoseResult r;
    r.pose = poses[i];
    r.truth = s.truthAt(t).at(0);
    vision::ToolTracker tracker(s.camera(), {tool});
    const vision::ToolState* st = nullptr;
    for (int k = 0; k < options.exposures; ++k) {
      // Pose i's frames are numbered exposures·i + k whichever poses are tracked.
      const int frame = options.exposures * static_cast<int>(i) + k;
      st = &tracker.process(s.expose(*radiance, frame), k, k * 1000.0 / 30.0).at(0);
    }
    if (st && st->visible) {
      r.tracked = true;
      r.estimateMm = st->positionMm;
      r.pixel = st->pixel;
      r.breadthPx = st->breadthPx;
    }
    out.push_back(r);
  }
  return out;
}

std::vector<DepthRow> summarise(const std::vector<PoseResult>& poses) {
  std::map<int, DepthRow> rows;
  for (const PoseResult& p : poses) {
    DepthRow& row = rows[p.pose.depthBin];
    row.depth = p.pose.depthBin;
    if (!p.tracked) {
      ++row.lost;
      continue;
    }
    const Eigen::Vector3d e = p.error();
    row.mean += e;
    row.rms += e.cwiseProduct(e);
    ++row.n;
  }
  std::vector<DepthRow> out;
  for (auto& [depth, row] : rows) {
    (void)depth;
    if (row.n > 0) {
      row.mean /= row.n;
      row.rms = (row.rms / row.n).cwiseSqrt();
    }
    out.push_back(row);
  }
  return out;
}

std::vector<PixelScaleRow> pixelScale(const std::vector<PoseResult>& gridPoses, const vision::ToolSpec& tool,
                                      const camera::CameraModel& camera) {
  std::map<int, PixelScaleRow> rows;
  for (const PoseResult& p : gridPoses) {
    PixelScaleRow& row = rows[p.pose.depthBin];
    row.depth = p.pose.depthBin;
    if (!p.tracked) continue;
    row.measuredPxPerMm += p.breadthPx / tool.diameterMm;
    row.truthPxPerMm += p.truth.breadthPx / tool.diameterMm;
    ++row.n;
  }
  std::vector<PixelScaleRow> out;
  for (auto& [depth, row] : rows) {
    if (row.n > 0) {
      row.measuredPxPerMm /= row.n;
      row.truthPxPerMm /= row.n;
    }
    row.theoryPxPerMm = camera.fx / depth;  // thesis eq. (1): f / z
    out.push_back(row);
  }
  return out;
}

Result<TrackingReport> runTrackingReport(const gfx::Context& ctx, const ProtocolOptions& options) {
  TrackingReport report;
  report.options = options;
  report.tool = protocolTool();
  const camera::CameraModel pinhole = protocolCamera(false), wide = protocolCamera(true);
  struct Job {
    PoseSet set;
    std::string title;
    camera::CameraModel camera;
    std::vector<ProtocolPose> poses;
  };
  const int randomCount = options.quick ? std::min(options.randomPoses, 8) : options.randomPoses;
  const std::vector<Job> jobs{
      {PoseSet::Grid, "9 grid points per depth", pinhole,
       gridPoses(PoseSet::Grid, protocolDepths(PoseSet::Grid, options.quick))},
      {PoseSet::Rods, "on top of 5 rods (thesis fig. 2.11)", pinhole, rodPoses()},
      {PoseSet::Distorted, "9 grid points per depth, k1 = -0.28", wide,
       gridPoses(PoseSet::Distorted, protocolDepths(PoseSet::Distorted, options.quick))},
      {PoseSet::Random, "random positions over 80 % of the FOV, shaft 50-90 deg from the view ray", pinhole,
       randomPoses(pinhole, randomCount, options.seed)},
  };
  for (const Job& job : jobs) {
    auto results = trackPoses(ctx, job.camera, job.poses, options);
    if (!results) return results.error();
    SetReport set;
    set.set = job.set;
    set.title = job.title;
    set.camera = job.camera;
    set.poses = std::move(results).value();
    set.rows = summarise(set.poses);
    if (job.set == PoseSet::Grid) report.pixelScale = pixelScale(set.poses, report.tool, job.camera);
    report.sets.push_back(std::move(set));
  }
  return report;
}

}  // namespace ts::report
