// Renderer frame time: upload of a new video frame + draw + fence wait (no
// read-back) with 200 line segments, 50 markers and 20 text labels over video;
// and the upload of a 1080p BGR frame alone. Lavapipe's own full-screen fill
// at 1080p runs in the same binary as the baseline (BM_ClearOnly).
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <random>

#include "bench_context.hpp"
#include "engine/offscreen_target.hpp"
#include "engine/renderer.hpp"

namespace {

struct Rig {
  std::unique_ptr<ts::gfx::OffscreenTarget> target;
  std::unique_ptr<ts::gfx::Renderer> renderer;
  ts::gfx::Intrinsics k;
  std::vector<cv::Mat> videos;  // a few different frames so each upload is real
};

Rig makeRig(int w, int h) {
  Rig r;
  r.k.width = w;
  r.k.height = h;
  r.k.fx = r.k.fy = 500.0 * w / 640.0;
  r.k.cx = (w - 1) / 2.0;
  r.k.cy = (h - 1) / 2.0;
  r.target =
      std::move(ts::gfx::OffscreenTarget::create(
                    ts::bench::context(), {static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h)}))
          .value();
  r.renderer = std::move(ts::gfx::Renderer::create(ts::bench::context(), *r.target, r.k)).value();
  for (int i = 0; i < 3; ++i) {
    cv::Mat v(h, w, CV_8UC3);
    cv::randu(v, 0, 256);
    r.videos.push_back(v);
  }
  return r;
}

void fillOverlay(ts::gfx::FrameContent& f, const Rig& r, int frame) {
  f.overlay.setCamera(r.k);
  std::mt19937 rng(static_cast<unsigned>(frame));
  std::uniform_real_distribution<double> ux(0, r.k.width - 1), uy(0, r.k.height - 1);
  for (int i = 0; i < 200; ++i) {
    const std::array<glm::dvec2, 2> seg{glm::dvec2(ux(rng), uy(rng)), glm::dvec2(ux(rng), uy(rng))};
    f.overlay.polyline(seg, false, 2.0f, glm::vec4(0, 1, 0, 1));
  }
  for (int i = 0; i < 50; ++i) {
    f.overlay.marker({ux(rng), uy(rng)}, static_cast<ts::gfx::MarkerShape>(i % 3), 12, 2,
                     glm::vec4(1, 1, 0, 1));
  }
  for (int i = 0; i < 20; ++i) {
    f.overlay.text("Tool " + std::to_string(i % 10) + " 42 mm",
                   {static_cast<float>(ux(rng)), static_cast<float>(uy(rng))}, 16, glm::vec4(1));
  }
}

void BM_FrameOverVideo(benchmark::State& state) {
  Rig r = makeRig(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  ts::gfx::FrameContent f;
  int frame = 0;
  for (int i = 0; i < 4; ++i) {  // warm-up: glyphs, buffers
    f.clear();
    f.video = &r.videos[0];
    fillOverlay(f, r, i);
    (void)r.renderer->render(f);
  }
  r.renderer->waitIdle();
  r.renderer->markWarm();
  const double cpu0 = ts::bench::processCpuSeconds();
  for (auto _ : state) {
    f.clear();
    f.video = &r.videos[static_cast<std::size_t>(frame % 3)];
    fillOverlay(f, r, frame++);
    if (!r.renderer->render(f).ok()) state.SkipWithError("render failed");
    r.renderer->waitIdle();  // the frame's fence: drawing is finished
  }
  state.counters["late_allocations"] = static_cast<double>(r.renderer->lateAllocations());
  state.counters["process_cpu_ms"] =
      1e3 * (ts::bench::processCpuSeconds() - cpu0) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_FrameOverVideo)
    ->Args({640, 480})
    ->Args({1920, 1080})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The same frame split into its parts (arg 2: 1 video only, 2 lines+markers only, 3 text only,
// 4 the 200 lines alone, 5 the 50 markers alone in the full frame's mix of shapes), to see where
// the frame time goes.
void BM_FramePart(benchmark::State& state) {
  Rig r = makeRig(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const int part = static_cast<int>(state.range(2));
  ts::gfx::FrameContent f;
  ts::gfx::FrameContent full;
  int frame = 0;
  auto build = [&](int i) {
    f.clear();
    full.clear();
    fillOverlay(full, r, i);
    if (part == 1) f.video = &r.videos[static_cast<std::size_t>(i % 3)];
    f.overlay.setCamera(r.k);
    if (part == 2) {
      std::mt19937 rng(static_cast<unsigned>(i));
      std::uniform_real_distribution<double> ux(0, r.k.width - 1), uy(0, r.k.height - 1);
      for (int k = 0; k < 200; ++k) {
        const std::array<glm::dvec2, 2> seg{glm::dvec2(ux(rng), uy(rng)), glm::dvec2(ux(rng), uy(rng))};
        f.overlay.polyline(seg, false, 2.0f, glm::vec4(0, 1, 0, 1));
      }
      for (int k = 0; k < 50; ++k)
        f.overlay.marker({ux(rng), uy(rng)}, ts::gfx::MarkerShape::Plus, 12, 2, glm::vec4(1));
    }
    if (part == 3) {
      for (const auto& t : full.overlay.texts()) f.overlay.text(t.text, t.baseline, t.sizePx, t.color);
    }
    if (part == 4 || part == 5) {
      std::mt19937 rng(static_cast<unsigned>(i));
      std::uniform_real_distribution<double> ux(0, r.k.width - 1), uy(0, r.k.height - 1);
      for (int k = 0; k < 200; ++k) {
        const std::array<glm::dvec2, 2> seg{glm::dvec2(ux(rng), uy(rng)), glm::dvec2(ux(rng), uy(rng))};
        if (part == 4) f.overlay.polyline(seg, false, 2.0f, glm::vec4(0, 1, 0, 1));
      }
      for (int k = 0; k < 50 && part == 5; ++k) {
        f.overlay.marker({ux(rng), uy(rng)}, static_cast<ts::gfx::MarkerShape>(k % 3), 12, 2,
                         glm::vec4(1, 1, 0, 1));
      }
    }
  };
  for (int i = 0; i < 4; ++i) {
    build(i);
    (void)r.renderer->render(f);
  }
  r.renderer->waitIdle();
  const double cpu0 = ts::bench::processCpuSeconds();
  for (auto _ : state) {
    build(frame++);
    if (!r.renderer->render(f).ok()) state.SkipWithError("render failed");
    r.renderer->waitIdle();
  }
  state.counters["process_cpu_ms"] =
      1e3 * (ts::bench::processCpuSeconds() - cpu0) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_FramePart)
    ->ArgNames({"w", "h", "part"})
    ->Args({640, 480, 1})
    ->Args({640, 480, 2})
    ->Args({640, 480, 3})
    ->Args({640, 480, 4})
    ->Args({640, 480, 5})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_ClearOnly(benchmark::State& state) {
  Rig r = makeRig(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  ts::gfx::FrameContent f;
  (void)r.renderer->render(f);
  r.renderer->waitIdle();
  for (auto _ : state) {
    if (!r.renderer->render(f).ok()) state.SkipWithError("render failed");
    r.renderer->waitIdle();
  }
}
BENCHMARK(BM_ClearOnly)->Args({640, 480})->Args({1920, 1080})->Unit(benchmark::kMillisecond)->UseRealTime();

// Upload only: BGR -> RGBA into the staging ring, copy to the image, no overlay.
void BM_VideoUpload1080p(benchmark::State& state) {
  Rig r = makeRig(64, 64);
  ts::gfx::FrameContent f;
  std::vector<cv::Mat> frames;
  for (int i = 0; i < 3; ++i) {
    cv::Mat v(1080, 1920, CV_8UC3);
    cv::randu(v, 0, 256);
    frames.push_back(v);
  }
  f.video = &frames[0];
  (void)r.renderer->render(f);
  r.renderer->waitIdle();
  int i = 0;
  for (auto _ : state) {
    f.video = &frames[static_cast<std::size_t>(i++ % 3)];
    if (!r.renderer->render(f).ok()) state.SkipWithError("render failed");
    r.renderer->waitIdle();
  }
}
BENCHMARK(BM_VideoUpload1080p)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
