// The viewer's "sim:SCRIPT.toml" source: the simulated endoscope with its own
// camera and its scripted handle switch, registered with the viewer by the
// binary (the viewer library does not link the simulator).
#include <cmath>

#include "app/camera/camera_file.hpp"
#include "app/cli.hpp"
#include "app/sim/simulator.hpp"
#include "app/viewer/viewer_source.hpp"
#include "app/vision/tool_spec.hpp"
#include "engine/context.hpp"

namespace ts::cli {
namespace {

struct SimOwner {
  std::unique_ptr<gfx::Context> ctx;  // the simulator's own GPU context: it may render on the capture thread
  std::unique_ptr<sim::Simulator> sim;  // destroyed before its context
};

Result<viewer::ViewerSource> openSimSource(const std::string& spec, const viewer::ViewerConfig& config) {
  const std::string path = spec.substr(4);
  if (path.empty()) return makeError(spec + ": expected sim:SCRIPT.toml");
  auto script = sim::loadMotionScript(path);
  if (!script) return script.error();
  auto tools = vision::loadToolSpecs(config.tools);
  if (!tools) return tools.error();
  camera::CameraModel cam = camera::defaultCamera(script->width, script->height);
  if (!config.calibration.empty()) {
    auto c = camera::loadCameraModel(config.calibration);
    if (!c) return c.error();
    cam = sim::fitCameraToSize(*c, script->width, script->height);
  }
  auto owner = std::make_shared<SimOwner>();
  auto ctx = gfx::Context::create({});
  if (!ctx) return ctx.error();
  owner->ctx = std::move(*ctx);
  auto simulator = sim::Simulator::create(*owner->ctx, *script, *tools, cam);
  if (!simulator) return simulator.error();
  owner->sim = std::move(*simulator);

  viewer::ViewerSource s;
  s.frames = std::make_unique<sim::SimulatorSource>(*owner->sim, config.loop);
  s.camera = owner->sim->camera();
  // The handle switch: a button is down when any script tool presses it (one radio switch).
  // Looped, the script's time is the stream time modulo its length.
  const sim::MotionScript* sc = &owner->sim->script();
  const double loopS = config.loop ? static_cast<double>(owner->sim->frameCount()) / sc->fps : 0.0;
  s.switchAt = [sc, loopS](double tS) {
    if (loopS > 0) tS = std::fmod(tS, loopS);
    interaction::SwitchState st;
    for (const sim::ToolTrack& track : sc->tools) {
      const sim::Keyframe k = sim::poseAt(track, tS);
      st.button1 = st.button1 || k.switches[0];
      st.button2 = st.button2 || k.switches[1];
    }
    return st;
  };
  s.owner = owner;
  return s;
}

}  // namespace

void registerSimSourceForViewer() { viewer::registerSourceScheme("sim:", openSimSource); }

}  // namespace ts::cli
