// BM_ViewerFrame/<W>/<H>/<volume>: one lock-step frame of `toolsight view` —
// the tracker, the switch, the menu and cube state machines, the surgeon view
// composited (fence waited) and the scan view — on the demo session's frames
// with its overlays (examples/demo/toolsight.toml: ring menu, cube, markers,
// status line, and with volume = 1 the phantom CT in the cube). The frames are
// rendered by the simulator beforehand, so its rendering is not timed. One
// frame is the time between two next() calls of the source; the reported time
// is the median frame, with p99 and the process CPU per frame as counters.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "app/sim/simulator.hpp"
#include "app/viewer/viewer_config.hpp"
#include "app/viewer/viewer_session.hpp"
#include "app/viewer/viewer_source.hpp"
#include "app/vision/tool_spec.hpp"
#include "bench_context.hpp"

namespace {

namespace fs = std::filesystem;
using namespace ts;

const fs::path kDemo = fs::path(TOOLSIGHT_SOURCE_DIR) / "examples" / "demo";
constexpr int kFrames = 60;  // 2 s of the demo: the grasper enters the ring and dwells on CT

struct Recording {
  camera::CameraModel camera;
  double fps = 30;
  std::vector<cv::Mat> images;
  std::vector<std::array<bool, 2>> switches;  // per frame, OR over the tools (one radio switch)
};

// The demo session's first kFrames frames at w x h, rendered once per size.
const Recording& recording(int w, int h) {
  static std::map<std::pair<int, int>, Recording> cache;  // NOLINT: rendered once per size
  if (auto it = cache.find({w, h}); it != cache.end()) return it->second;
  auto script = sim::loadMotionScript(kDemo / "session.toml");
  auto tools = vision::loadToolSpecs(kDemo / "tools.toml");
  if (!script || !tools) std::abort();
  script->width = w;
  script->height = h;
  auto simulator = sim::Simulator::create(bench::context(), *script, *tools, camera::defaultCamera(w, h));
  if (!simulator) std::abort();
  Recording r;
  r.camera = (*simulator)->camera();
  r.fps = script->fps;
  for (int i = 0; i < kFrames; ++i) {
    auto f = (*simulator)->frame(i);
    if (!f) std::abort();
    r.images.push_back(f->image);
    std::array<bool, 2> sw{false, false};
    for (const sim::ToolTruth& t : f->truth) {
      sw[0] = sw[0] || t.switches[0];
      sw[1] = sw[1] || t.switches[1];
    }
    r.switches.push_back(sw);
  }
  return cache.emplace(std::pair{w, h}, std::move(r)).first->second;
}

// Plays a recording and stamps every next() call: the interval between two
// calls is one viewer frame in lock-step.
class TimedSource final : public frames::FrameSource {
 public:
  explicit TimedSource(const Recording& r) : r_(r) {}
  Result<bool> next(frames::Frame& f) override {
    wallMs.push_back(frames::steadyNowMs());
    cpuS.push_back(bench::processCpuSeconds());
    if (index_ >= static_cast<std::int64_t>(r_.images.size())) return false;
    f.bgr = r_.images[static_cast<std::size_t>(index_)];
    f.index = index_;
    f.timeMs = 1000.0 * static_cast<double>(index_) / r_.fps;
    f.capturedAtMs = frames::steadyNowMs();
    ++index_;
    return true;
  }
  [[nodiscard]] int width() const override { return r_.camera.width; }
  [[nodiscard]] int height() const override { return r_.camera.height; }
  [[nodiscard]] double fps() const override { return r_.fps; }
  [[nodiscard]] std::int64_t frameCount() const override {
    return static_cast<std::int64_t>(r_.images.size());
  }
  [[nodiscard]] std::string name() const override { return "bench:"; }

  std::vector<double> wallMs, cpuS;

 private:
  const Recording& r_;
  std::int64_t index_ = 0;
};

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
  return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

void BM_ViewerFrame(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const bool withVolume = state.range(2) != 0;
  const Recording& rec = recording(w, h);
  TimedSource* timed = nullptr;
  viewer::registerSourceScheme("bench:", [&](const std::string&, const viewer::ViewerConfig&) {
    viewer::ViewerSource s;
    auto src = std::make_unique<TimedSource>(rec);
    timed = src.get();
    s.frames = std::move(src);
    s.camera = rec.camera;
    s.switchAt = [&rec](double tS) {
      const auto i = std::min(rec.switches.size() - 1, static_cast<std::size_t>(std::lround(tS * rec.fps)));
      return interaction::SwitchState{rec.switches[i][0], rec.switches[i][1], true};
    };
    return Result<viewer::ViewerSource>(std::move(s));
  });
  std::vector<double> frameMs, frameCpuMs;
  for (auto _ : state) {
    viewer::ViewerConfig c;
    if (auto st = viewer::loadViewerConfig(kDemo / "toolsight.toml", c); !st) {
      state.SkipWithError(st.message().c_str());
      return;
    }
    c.source = "bench:";
    c.headless = true;
    c.lockstep = true;
    c.video = false;
    if (!withVolume) c.volume.clear();
    auto session = viewer::ViewerSession::create(c);
    if (!session) {
      state.SkipWithError(session.message().c_str());
      return;
    }
    auto summary = (*session)->run();
    if (!summary || !timed) {
      state.SkipWithError(summary ? "no source" : summary.message().c_str());
      return;
    }
    // Frame i is the interval from next() i+1 to next() i+2: frame 0 warms up.
    for (std::size_t i = 2; i + 1 < timed->wallMs.size(); ++i) {
      frameMs.push_back(timed->wallMs[i + 1] - timed->wallMs[i]);
      frameCpuMs.push_back(1000.0 * (timed->cpuS[i + 1] - timed->cpuS[i]));
    }
    state.SetIterationTime(percentile(frameMs, 0.5) / 1000.0);
  }
  state.counters["median_ms"] = percentile(frameMs, 0.5);
  state.counters["p99_ms"] = percentile(frameMs, 0.99);
  state.counters["process_cpu_ms"] = percentile(frameCpuMs, 0.5);
  state.counters["frames"] = static_cast<double>(frameMs.size());
}

BENCHMARK(BM_ViewerFrame)
    ->ArgNames({"w", "h", "volume"})
    ->Args({640, 480, 0})
    ->Args({640, 480, 1})
    ->Args({1920, 1080, 0})
    ->UseManualTime()
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
