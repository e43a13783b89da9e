// toolsight view [SOURCE] [--config toolsight.toml] [options]: the live augmented feed (docs/VIEWER.md).
#include <cmath>
#include <iostream>
#include <sstream>

#include "app/cli.hpp"
#include "app/cli_flags.hpp"
#include "app/viewer/replay_source.hpp"
#include "app/viewer/video_output.hpp"
#include "app/viewer/viewer_session.hpp"
#include "core/output_guard.hpp"

namespace ts::cli {
namespace {

struct ViewArgs {
  std::string source, config, calibration, tools, scans, volume, switchSource, pointerTool, menu, out, events,
      size, record, replay, keyframes;
  std::int64_t frames = 0;
  double fps = 30;
  bool headless = false, lockstep = false, realtime = false, noVideo = false, loop = false, predict = false,
       printConfig = false;
};

// "30,75,120": frame numbers from 0, strictly increasing.
Status parseKeyframes(const std::string& text, std::vector<std::int64_t>& frames) {
  const Error bad =
      makeError("--keyframes: expected increasing frame numbers N,N,... from 0, got '" + text + "'");
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (item.empty() || item.size() > 9 || item.find_first_not_of("0123456789") != std::string::npos)
      return bad;
    const std::int64_t n = std::stoll(item);
    if (!frames.empty() && n <= frames.back()) return bad;
    frames.push_back(n);
  }
  if (frames.empty() || text.back() == ',') return bad;
  return {};
}

// --events and the files --headless writes into --out (app/src/viewer/video_output.cpp) against every file
// the session reads.
Status checkOutputs(const viewer::ViewerConfig& c, const std::string& configFile) {
  const auto path = [](const std::string& spec) {
    if (spec.rfind("sim:", 0) == 0) return spec.substr(4);
    const bool device =
        spec.rfind("cam:", 0) == 0 || spec.rfind("gst:", 0) == 0 || spec.rfind("phantom:", 0) == 0;
    return device ? std::string() : spec;
  };
  const std::vector<NamedInput> inputs{{"SOURCE", path(c.source)},       {"--config", configFile},
                                       {"--calibration", c.calibration}, {"--tools", c.tools},
                                       {"--scans", c.scans, true},       {"--volume", path(c.volume), true}};
  std::vector<std::filesystem::path> outs{c.events, c.out};
  if (!c.out.empty())
    for (const char* name : {"surgeon.mp4", "surgeon.png", "surgeon", "scans.mp4", "scans.png", "scans"})
      outs.push_back(std::filesystem::path(c.out) / name);
  if (!c.out.empty())
    for (const std::int64_t k : c.keyframes)
      for (const char* name : {"surgeon", "scans"})
        outs.push_back(viewer::VideoOutput::keyframePath(c.out, name, k));
  return refuseOutputsThatAreInputs(outs, inputs);
}

int runView(const ViewArgs& a, const CLI::App& sub) {
  viewer::ViewerConfig c;
  auto given = [&](const char* name) { return sub.count(name) > 0; };
  if (given("--replay")) {  // the recording holds the source, the switch stream and the configuration
    if (!a.source.empty() || given("--config") || given("--switch"))
      return fail("--replay: takes no SOURCE, --config or --switch (the recording holds them)");
    if (auto st = viewer::loadReplayConfig(a.replay, c); !st) return fail(st.message());
  }
  if (!a.config.empty())
    if (auto st = viewer::loadViewerConfig(a.config, c); !st) return fail(st.message());
  if (!a.source.empty()) c.source = a.source;
  if (given("--calibration")) c.calibration = a.calibration;
  if (given("--tools")) c.tools = a.tools;
  if (given("--scans")) c.scans = a.scans;
  if (given("--volume")) c.volume = a.volume;
  if (given("--switch")) c.switchSource = a.switchSource;
  if (given("--pointer-tool")) c.pointerTool = a.pointerTool;
  if (given("--menu")) {
    auto m = viewer::parseMenuMode(a.menu, "--menu");
    if (!m) return fail(m.message());
    c.menu.mode = *m;
  }
  if (given("--out")) c.out = a.out;
  if (given("--events")) c.events = a.events;
  if (given("--frames")) {
    if (a.frames < 1)
      return fail("--frames: expected a positive frame count, got " + std::to_string(a.frames));
    c.frames = a.frames;
  }
  if (given("--fps")) {
    if (!std::isfinite(a.fps) || a.fps <= 0 || a.fps > 1000)
      return fail("--fps: expected a rate in (0, 1000]");
    c.fps = a.fps;
  }
  if (given("--size"))
    if (auto st = parseFrameSize(a.size, c.width, c.height); !st) return fail(st.message());
  if (given("--record")) c.record = a.record;
  if (given("--keyframes"))
    if (auto st = parseKeyframes(a.keyframes, c.keyframes); !st) return fail(st.message());
  if (a.headless) c.headless = true;
  if (a.lockstep) c.lockstep = true;
  if (a.realtime) c.realtime = true;
  if (a.noVideo) c.video = false;
  if (a.loop) c.loop = true;
  if (a.predict) c.predict = true;
  if (a.printConfig) {
    std::cout << viewer::toToml(c);
    return 0;
  }
  if (auto st = checkOutputs(c, a.config); !st) return fail(st.message());
  registerSimSourceForViewer();
  auto session = viewer::ViewerSession::create(c);
  if (!session) return fail(session.message());
  auto summary = (*session)->run();
  if (!summary) return fail(summary.message());
  const viewer::SessionSummary& s = *summary;
  std::ostringstream os;
  os << "view: " << s.frames << " frames, " << s.streamSeconds << " s of stream; " << s.stats.summary()
     << "\n";
  if (!s.eventsByType.empty()) {
    os << "events:";
    for (const auto& [type, n] : s.eventsByType) os << ' ' << type << '=' << n;
    os << '\n';
  }
  for (const std::string& out : s.outputs) os << "wrote " << out << '\n';
  std::cout << os.str();
  if (s.deviceLost) {
    std::cerr << "error: the GPU device was lost; the session log was written\n";
    return 4;
  }
  return 0;
}

}  // namespace

void registerView(CLI::App& app, Outcome& outcome) {
  auto a = std::make_shared<ViewArgs>();
  auto* sub = app.add_subcommand(
      "view", "The live augmented view: track the tools on the endoscope feed and draw the overlays");
  sub->add_option("SOURCE", a->source,
                  "cam:N, /dev/videoN, a video file, a directory of images, gst:PIPELINE or sim:SCRIPT.toml");
  sub->add_option(
      "--config", a->config,
      "toolsight.toml (docs/VIEWER.md); flags override it (default: none, every key at its default)");
  sub->add_option("--calibration", a->calibration,
                  "camera YAML (default: the config's; with sim: the simulator's own camera)");
  sub->add_option("--tools", a->tools, "tools.toml (default: the config's; required)");
  sub->add_option("--scans", a->scans, "scans folder for the scan view (default: the config's, else none)");
  sub->add_option("--volume", a->volume,
                  "volume in the cube's box: phantom:ct, phantom:mr or a series folder (default: the "
                  "config's, else none)");
  sub->add_option("--switch", a->switchSource,
                  "auto (sim: its scripted presses, else keyboard), serial:/dev/ttyUSB0[,BAUD], "
                  "keyboard[:K1,K2] or none (default: the config's, else auto)");
  sub->add_option("--pointer-tool", a->pointerTool, "the tool that points (default: the grasper)");
  sub->add_option("--menu", a->menu, "dwell, switch or gesture")->default_str("dwell");
  sub->add_option("--out", a->out,
                  "output folder for --headless (default: the config's; needed unless --no-video)");
  sub->add_option("--events", a->events,
                  "session log, JSON lines (docs/EVENTS.md; default: the config's, else none)");
  sub->add_option("--frames", a->frames, "stop after this many frames (default: the source's length)");
  sub->add_option("--fps", a->fps, "image directories: frame rate; cameras: requested rate")
      ->default_str("30");
  sub->add_option("--size", a->size, "cameras: requested size WxH (default: the camera's own)");
  sub->add_flag("--headless", a->headless, "render off-screen to OUT/surgeon.mp4 and OUT/scans.mp4");
  sub->add_flag("--lockstep", a->lockstep,
                "capture, track and render every frame in order (implied by --headless with a file or sim:)");
  sub->add_flag("--realtime", a->realtime,
                "headless too: play a file or sim: at its own rate on the threads (latency measurements)");
  sub->add_flag("--no-video", a->noVideo,
                "headless: no surgeon/scans videos, only --events and the statistics");
  sub->add_flag("--loop", a->loop, "video files and image directories: start again at the end");
  sub->add_flag("--predict", a->predict, "extrapolate the overlays to the newest frame");
  sub->add_option("--record", a->record,
                  "store what a replay needs (lossless frames, stamps, switch, config) in DIR; DIR must not "
                  "exist (default: no recording)");
  sub->add_option("--replay", a->replay,
                  "rerun a --record folder in lock-step: the same events and frames (flags override its "
                  "config; default: none)");
  sub->add_option("--keyframes", a->keyframes,
                  "headless: also write these frames (N,N,... from 0) as OUT/surgeon_NNNNNN.png and "
                  "OUT/scans_NNNNNN.png");
  sub->add_flag("--print-config", a->printConfig, "print the effective configuration as TOML and exit");
  sub->footer(
      "Example: toolsight view sim:examples/demo/session.toml --tools examples/demo/tools.toml --headless "
      "--out out");
  sub->callback([&outcome, a, sub] { outcome.status = runView(*a, *sub); });
}

}  // namespace ts::cli
