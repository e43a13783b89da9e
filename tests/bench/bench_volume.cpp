// Volume overlay: the phantom CT (256x256x96) ray-marched at 128 steps per ray
// inside a box filling most of the view, over video, at 640x480 and 1920x1080
// (upload of the video frame + draw + fence wait), one ray per pixel (half=0, the
// default) and marched at half resolution with edge-aware upsampling (half=1); and
// the volume upload.
#include <benchmark/benchmark.h>

#include <glm/gtc/matrix_transform.hpp>

#include "app/render/volume_source.hpp"
#include "bench_context.hpp"
#include "engine/offscreen_target.hpp"
#include "engine/renderer.hpp"
#include "scans/phantom.hpp"

namespace {

const ts::gfx::VolumeData& phantomCt() {
  static const ts::gfx::VolumeData v = ts::render::toVolumeData(ts::scans::phantom::ctVolume());
  return v;
}

void BM_VolumeFrame(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const auto mode = static_cast<ts::gfx::VolumeMode>(state.range(2));
  const bool half = state.range(3) != 0;
  ts::gfx::Intrinsics k;
  k.width = w;
  k.height = h;
  k.fx = k.fy = 500.0 * w / 640.0;
  k.cx = (w - 1) / 2.0;
  k.cy = (h - 1) / 2.0;
  auto target =
      std::move(ts::gfx::OffscreenTarget::create(
                    ts::bench::context(), {static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h)}))
          .value();
  auto renderer = std::move(ts::gfx::Renderer::create(ts::bench::context(), *target, k)).value();
  auto handle = renderer->addVolume(phantomCt());
  if (!handle) {
    state.SkipWithError(handle.message().c_str());
    return;
  }
  cv::Mat video(h, w, CV_8UC3, cv::Scalar(60, 70, 160));
  ts::gfx::FrameContent f;
  f.video = &video;
  const ts::scans::TransferTable bone = ts::scans::transferPreset(ts::scans::TransferPreset::CtBone);
  auto transfer = renderer->addTransferFunction(ts::render::toTransferFunction(bone));
  if (!transfer) {
    state.SkipWithError(transfer.message().c_str());
    return;
  }
  ts::gfx::VolumeDraw d;
  d.volume = *handle;
  d.mode = mode;
  d.transfer = *transfer;
  // MIP: the grey window [-500, 1300] HU; DVR: the CT bone table's own.
  d.window = ts::render::toValueWindow(mode == ts::gfx::VolumeMode::Direct
                                           ? *bone.window
                                           : ts::scans::valueRange(ts::scans::Window{400, 1800}));
  d.isoValue = 250;
  d.steps = 128;
  d.halfResolution = half;
  // The 384 x 384 x 144 mm phantom at 520 mm: the box covers most of a 65° view.
  d.boxToCamera = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 520)) *
                  glm::rotate(glm::mat4(1.0f), -1.2f, glm::vec3(1, 0, 0)) *
                  glm::scale(glm::mat4(1.0f), glm::vec3(384, 384, 144));
  f.volumes.push_back(d);
  (void)renderer->render(f);
  renderer->waitIdle();
  const double cpu0 = ts::bench::processCpuSeconds();
  for (auto _ : state) {
    if (!renderer->render(f).ok()) state.SkipWithError("render failed");
    renderer->waitIdle();
  }
  // CPU time of every thread of the process (lavapipe's rasterizer threads included) per
  // frame: steadier than wall time when other work shares the machine.
  state.counters["process_cpu_ms"] = benchmark::Counter(1e3 * (ts::bench::processCpuSeconds() - cpu0) /
                                                        static_cast<double>(state.iterations()));
}
BENCHMARK(BM_VolumeFrame)
    ->ArgNames({"w", "h", "mode", "half"})
    ->Args({640, 480, 0, 1})
    ->Args({640, 480, 1, 1})
    ->Args({640, 480, 2, 1})
    ->Args({1920, 1080, 1, 1})
    // The reference, one ray per pixel, side by side with the half-resolution march.
    ->Args({640, 480, 0, 0})
    ->Args({640, 480, 1, 0})
    ->Args({640, 480, 2, 0})
    ->Args({1920, 1080, 1, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_VolumeUpload(benchmark::State& state) {
  const auto& v = phantomCt();
  ts::gfx::Intrinsics k;
  auto target = std::move(ts::gfx::OffscreenTarget::create(ts::bench::context(), {64, 64})).value();
  for (auto _ : state) {
    auto renderer = std::move(ts::gfx::Renderer::create(ts::bench::context(), *target, k)).value();
    auto t0 = std::chrono::steady_clock::now();
    auto h = renderer->addVolume(v);
    auto t1 = std::chrono::steady_clock::now();
    if (!h) state.SkipWithError("upload failed");
    state.SetIterationTime(std::chrono::duration<double>(t1 - t0).count());
  }
}
BENCHMARK(BM_VolumeUpload)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
