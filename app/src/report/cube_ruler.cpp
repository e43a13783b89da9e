// Thesis table 3.4's protocol: the scene, the script and one tracked run per depth.
#include "app/report/cube_ruler.hpp"

#include <cmath>

#include "app/interaction/cube_grab.hpp"
#include "app/report/tracking_protocol.hpp"
#include "app/sim/simulator.hpp"
#include "app/vision/tool_tracker.hpp"
#include "core/progress.hpp"

namespace ts::report {

namespace {

// The rulers (a steel rule's proportions) and their graduation.
struct RulerGeometry {
  double marginMm = 10;      // ruler beyond the cube's edge at each end: the cube's corner reads 10
  double widthMm = 10;       // across the graduated edge
  double thicknessMm = 1.5;  // behind the face (the face is the plane z = depth)
  double tickWidthMm = 0.3;
  double tickDepthMm = 0.1;                          // ticks stand this far in front of the face
  double tickMm = 2, tickFiveMm = 3, tickTenMm = 4;  // tick lengths: every mm, 5 mm, 10 mm
  Eigen::Vector3d bodyRgb{0.92, 0.9, 0.84};
  Eigen::Vector3d tickRgb{0.08, 0.08, 0.08};
};
const RulerGeometry kRuler;

// The shaft reaches in from the lower right, rising towards the lens, 67° from the
// view axis (the tracking protocol's grid angle, mirrored), clear of the rulers.
const Eigen::Vector3d kShaftTowardsTrocar = Eigen::Vector3d(1, 0.6, -0.5).normalized();
constexpr double kTrocarDistanceMm = 120;  // from the tip on the ruler

double tickLength(int mm) {
  return mm % 10 == 0 ? kRuler.tickTenMm : mm % 5 == 0 ? kRuler.tickFiveMm : kRuler.tickMm;
}

sim::Prop box(const Eigen::Vector3d& centre, const Eigen::Vector3d& size, const Eigen::Vector3d& rgb) {
  sim::Prop p;
  p.shape = sim::Prop::Shape::Box;
  p.centre = centre;
  p.axis = {0, 0, 1};
  p.xAxis = {1, 0, 0};
  p.size = size;
  p.rgb = rgb;
  return p;
}

interaction::ToolSample sampleOf(const vision::ToolState& st, const vision::ToolSpec& tool) {
  interaction::ToolSample t;
  t.name = st.tool;
  t.role = std::string(vision::roleName(tool.role));
  t.trusted = st.trusted();
  t.tipPx = st.pixel;
  t.tipMm = st.positionMm;
  return t;
}

}  // namespace

CubeRulerOptions CubeRulerOptions::quick() {
  CubeRulerOptions o;
  o.depthsMm = {50, 100};
  return o;
}

CubeRulerLayout cubeRulerLayout(const CubeRulerOptions& options, int depthMm) {
  CubeRulerLayout l;
  l.depthMm = depthMm;
  l.sideMm = options.cubeSideMm;
  const double half = 0.5 * l.sideMm;
  l.placedCentre = {0, 0, l.depthMm - half};
  l.startCentre = l.placedCentre - options.bringMm;
  // On the ray through the start centre, half a side deeper: the far face's depth.
  l.grabTip = l.startCentre * ((l.startCentre.z() + half) / l.startCentre.z());
  l.placeTip = l.grabTip + options.bringMm;
  l.trocar = l.placeTip + kTrocarDistanceMm * kShaftTowardsTrocar;
  l.rulerZeroXMm = -half - kRuler.marginMm;
  l.rulerZeroYMm = -half - kRuler.marginMm;
  return l;
}

std::vector<sim::Prop> rulerProps(const CubeRulerLayout& l) {
  const double half = 0.5 * l.sideMm, z = l.depthMm, m = kRuler.marginMm, w = kRuler.widthMm;
  const double bodyZ = z + 0.5 * kRuler.thicknessMm, tickZ = z - 0.5 * kRuler.tickDepthMm;
  std::vector<sim::Prop> props;
  // x ruler: above the cube's far face, graduated edge at y = -half, 0 mark at rulerZeroXMm.
  props.push_back(
      box({0, -half - 0.5 * w, bodyZ}, {l.sideMm + 2 * m, w, kRuler.thicknessMm}, kRuler.bodyRgb));
  // y ruler: left of it, graduated edge at x = -half, from the corner down (the x ruler covers the corner).
  props.push_back(
      box({-half - 0.5 * w, 0.5 * m, bodyZ}, {w, l.sideMm + m, kRuler.thicknessMm}, kRuler.bodyRgb));
  const int marks = static_cast<int>(std::lround(l.sideMm + 2 * m));
  for (int mm = 0; mm <= marks; ++mm) {
    const double len = tickLength(mm);
    props.push_back(box({l.rulerZeroXMm + mm, -half - 0.5 * len, tickZ},
                        {kRuler.tickWidthMm, len, kRuler.tickDepthMm}, kRuler.tickRgb));
    if (l.rulerZeroYMm + mm >= -half)
      props.push_back(box({-half - 0.5 * len, l.rulerZeroYMm + mm, tickZ},
                          {len, kRuler.tickWidthMm, kRuler.tickDepthMm}, kRuler.tickRgb));
  }
  return props;
}

sim::MotionScript cubeRulerScript(const CubeRulerOptions& options, const CubeRulerLayout& l,
                                  std::uint32_t seed) {
  const CubeRulerTimeline tl;
  sim::MotionScript s;
  s.source = "report cube";
  s.width = options.width;
  s.height = options.height;
  s.fps = options.fps;
  s.durationS = tl.endS;
  s.scene.noiseSigma = options.noiseSigma;
  s.scene.seed = seed;
  s.scene.jaws = options.jaws;
  s.scene.subpixelPasses = options.subpixelPasses;
  s.props = rulerProps(l);
  sim::ToolTrack track;
  track.name = protocolTool().name;
  auto key = [&](double t, const Eigen::Vector3d& tip, bool button1) {
    sim::Keyframe k;
    k.t = t;
    k.tip = tip;
    k.entry = l.trocar;
    k.switches = {button1, false};
    track.keyframes.push_back(k);
  };
  key(0, l.grabTip, false);
  key(tl.pressS, l.grabTip, true);
  key(tl.carryFromS, l.grabTip, true);
  key(tl.carryToS, l.placeTip, true);
  key(tl.releaseS, l.placeTip, false);
  s.tools.push_back(track);
  return s;
}

double rulerReading(const camera::CameraModel& camera, const CubeRulerLayout& layout,
                    const Eigen::Vector3d& pointMm, int axis) {
  const Eigen::Vector3d ray = camera.ray(camera.project(pointMm));
  const Eigen::Vector3d onRuler = ray * (layout.depthMm / ray.z());
  return onRuler[axis] - (axis == 0 ? layout.rulerZeroXMm : layout.rulerZeroYMm);
}

bool CubeRulerRow::withinTolerance(double sideMm) const {
  return placed() && std::abs(lengthXMm - sideMm) <= kCubeRulerToleranceMm &&
         std::abs(lengthYMm - sideMm) <= kCubeRulerToleranceMm;
}

Result<CubeRulerRow> runCubeRulerDepth(const gfx::Context& ctx, const CubeRulerOptions& options, int depthMm,
                                       std::uint32_t seed) {
  const CubeRulerLayout layout = cubeRulerLayout(options, depthMm);
  const vision::ToolSpec tool = protocolTool();
  const sim::MotionScript script = cubeRulerScript(options, layout, seed);
  auto created =
      sim::Simulator::create(ctx, script, {tool}, camera::defaultCamera(options.width, options.height));
  if (!created) return makeError("report cube: " + created.message());
  sim::Simulator& sim = **created;
  const camera::CameraModel& camera = sim.camera();
  vision::ToolTracker tracker(camera, {tool});
  interaction::CubeGrab grab(
      tool.name, {camera.fx, camera.fy, camera.cx, camera.cy}, {},
      interaction::VirtualCube(layout.startCentre, Eigen::Quaterniond::Identity(), options.cubeSideMm));
  CubeRulerRow row;
  row.depthMm = depthMm;
  cv::Mat radiance;
  sim::Keyframe rendered;
  for (int i = 0; i < sim.frameCount(); ++i) {
    const double t = i / script.fps;
    // A held pose is rendered once and exposed with fresh noise each frame.
    const sim::Keyframe pose = sim::poseAt(script.tools.front(), t);
    if (radiance.empty() || pose.tip != rendered.tip || pose.entry != rendered.entry) {
      auto r = sim.renderRadiance(t);
      if (!r) return makeError("report cube: " + r.message());
      radiance = std::move(r).value();
      rendered = pose;
    }
    const sim::ToolTruth truth = sim.truthAt(t).at(0);
    const vision::ToolState& st = tracker.process(sim.expose(radiance, i), i, 1000.0 * t).at(0);
    interaction::FrameInput in;
    in.tS = t;
    in.frameIndex = i;
    in.tools.push_back(sampleOf(st, tool));
    in.buttons = {truth.switches[0], truth.switches[1], true};
    for (const interaction::Event& e : grab.update(in)) {
      if (e.type == "cube_grabbed" && row.releaseReason.empty())
        row.grabbedCentre = e.fields.value("point", "") == "centre";
      if (e.type == "cube_released" && row.releaseReason.empty())
        row.releaseReason = e.fields.value("reason", "");
    }
    if (grab.grabbed()) row.tipErrorMm = st.positionMm - truth.positionMm;
  }
  const interaction::VirtualCube& cube = grab.cube();
  row.farFaceDepthMm = 0.25 * (cube.corner(4) + cube.corner(5) + cube.corner(6) + cube.corner(7)).z();
  row.lengthXMm =
      rulerReading(camera, layout, cube.corner(5), 0) - rulerReading(camera, layout, cube.corner(4), 0);
  row.lengthYMm =
      rulerReading(camera, layout, cube.corner(7), 1) - rulerReading(camera, layout, cube.corner(4), 1);
  return row;
}

Result<CubeRulerReport> runCubeRulerReport(const gfx::Context& ctx, const CubeRulerOptions& options) {
  CubeRulerReport report;
  report.options = options;
  Progress progress("report cube: depths", static_cast<std::int64_t>(options.depthsMm.size()));
  for (std::size_t k = 0; k < options.depthsMm.size(); ++k) {
    progress.update(static_cast<std::int64_t>(k));
    auto row =
        runCubeRulerDepth(ctx, options, options.depthsMm[k], options.seed + static_cast<std::uint32_t>(k));
    if (!row) return row.error();
    report.rows.push_back(*row);
  }
  return report;
}

}  // namespace ts::report
