// toolsight sim SCRIPT [--calibration cam.yml] --tools tools.toml --out DIR [--frames | --codec
// mp4v|lossless]
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <vector>

#include "app/camera/camera_file.hpp"
#include "app/cli.hpp"
#include "app/frames/lossless_video.hpp"
#include "app/sim/simulator.hpp"
#include "core/atomic_file.hpp"
#include "core/log.hpp"
#include "core/number_text.hpp"
#include "core/output_guard.hpp"
#include "core/progress.hpp"
#include "engine/context.hpp"

namespace ts::cli {

namespace {

namespace fs = std::filesystem;
namespace tv = ts::vision;

struct SimArgs {
  std::string script, calibration, tools, out;
  bool frames = false;
  std::string codec = "mp4v";  // "mp4v" (video.mp4) or "lossless" (video.mkv in FFV1, else frames/)
};

// The outputs, written under temporary names and renamed only once all are
// complete; on any early return the temporaries are removed.
Status commit(std::vector<StagedFile>& files) {
  for (StagedFile& s : files) {
    if (auto st = s.commit(); !st) return st;
  }
  return {};
}

// The files sim writes into --out, checked against its inputs before anything is read.
Status checkOutputs(const SimArgs& a) {
  const fs::path dir(a.out);
  return refuseOutputsThatAreInputs(
      {dir, dir / "truth.csv", dir / "switches.csv", dir / "camera.yml", dir / "video.mp4", dir / "video.mkv",
       dir / "frames"},
      {{"SCRIPT", a.script}, {"--calibration", a.calibration}, {"--tools", a.tools}});
}

int runSim(const SimArgs& a) {
  if (auto st = checkOutputs(a); !st) return fail(st.message());
  auto script = sim::loadMotionScript(a.script);
  if (!script) return fail(script.message());
  auto tools = tv::loadToolSpecs(a.tools);
  if (!tools) return fail(tools.message());
  camera::CameraModel cam;
  if (!a.calibration.empty()) {
    auto c = camera::loadCameraModel(a.calibration);
    if (!c) return fail(c.message());
    cam = *c;
  } else {
    cam = camera::defaultCamera(script->width, script->height);
  }
  if (cam.width != script->width || cam.height != script->height) {
    log::info("sim: calibration " + std::to_string(cam.width) + "x" + std::to_string(cam.height) +
              " scaled to the script's " + std::to_string(script->width) + "x" +
              std::to_string(script->height));
    cam = sim::fitCameraToSize(cam, script->width, script->height);
  }
  auto ctx = gfx::Context::create({});
  if (!ctx) return fail(ctx.message());
  auto simulator = sim::Simulator::create(**ctx, *script, *tools, cam);
  if (!simulator) return fail(simulator.message());
  sim::Simulator& s = **simulator;

  const fs::path dir(a.out);
  if (auto st = prepareFolderOutput(dir); !st) return fail(st.message());
  std::error_code ec;
  std::vector<StagedFile> staged;
  staged.emplace_back(dir / "truth.csv");
  staged.emplace_back(dir / "switches.csv");
  std::ofstream truth(staged[0].tmp(), std::ios::binary | std::ios::trunc),
      switches(staged[1].tmp(), std::ios::binary | std::ios::trunc);
  if (!truth || !switches) return fail(a.out + ": cannot be written");
  truth << "frame,t_ms,tool,visible,u,v,breadth_px,x_mm,y_mm,z_mm,visible_fraction\n";
  switches << "frame,t_ms,tool,switch1,switch2,jaw_deg\n";

  staged.emplace_back(dir / "camera.yml");
  // The camera the frames are rendered with, as --calibration reads it: track runs on the output as is.
  // The FOV circle is kept unless it covers the whole frame (a rectangular camera has none).
  camera::CameraModel rendered = s.camera();
  if (rendered.fov && !(rendered.fov->radius < 0.5 * std::hypot(rendered.width, rendered.height)))
    rendered.fov.reset();
  if (auto st = camera::saveCameraModel(rendered, staged.back().tmp()); !st) {
    return fail(st.message());
  }

  bool frames = a.frames;
  const bool lossless = a.codec == "lossless";
  const fs::path videoFile = dir / (lossless ? "video.mkv" : "video.mp4");
  cv::VideoWriter video;
  const fs::path videoTmp = stagingPath(videoFile), framesTmp = stagingPath(dir / "frames");
  const cv::Size size(script->width, script->height);
  if (!frames && lossless) {
    // FFV1 only where this FFmpeg gives every frame back bit-exactly (probed in a staged scratch folder).
    StagedFile probe(dir / "codec-probe");
    fs::create_directories(probe.tmp(), ec);
    if (!ec && ts::frames::ffv1IsLossless(probe.tmp()) &&
        ts::frames::openFfv1Writer(video, videoTmp, script->fps, size)) {
      std::cout << "sim: lossless: FFV1 in " << videoFile.string() << '\n';
      staged.emplace_back(videoFile);
    } else {
      std::cout << "sim: lossless: FFV1 is not read back bit-exactly here, writing PNG frames to "
                << (dir / "frames").string() << " instead\n";
      frames = true;
    }
  } else if (!frames) {
    video.open(videoTmp.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), script->fps, size, true);
    if (!video.isOpened()) {
      std::cout << "sim: the mp4v codec is unavailable here, writing PNG frames to "
                << (dir / "frames").string() << " instead\n";
      frames = true;
    } else {
      staged.emplace_back(videoFile);
    }
  }
  if (frames) {
    fs::remove_all(framesTmp, ec);
    fs::create_directories(framesTmp, ec);
    if (ec) return fail(framesTmp.string() + ": " + ec.message());
    staged.emplace_back(dir / "frames");
  }

  const int n = s.frameCount();
  Progress progress("sim", n);
  for (int i = 0; i < n; ++i) {
    progress.update(i);
    auto f = s.frame(i);
    if (!f) return fail(f.message());
    if (frames) {
      char name[32];
      std::snprintf(name, sizeof name, "%06d.png", i);
      if (!cv::imwrite((framesTmp / name).string(), f->image)) {
        return fail((framesTmp / name).string() + ": cannot be written");
      }
    } else {
      video.write(f->image);
    }
    for (const sim::ToolTruth& t : f->truth) {
      truth << i << ',' << fixedText(f->timeMs, 3) << ',' << t.tool << ',' << (t.visible ? 1 : 0) << ',';
      if (t.positionMm.z() > 1.0) {
        truth << fixedText(t.pixel.x(), 3) << ',' << fixedText(t.pixel.y(), 3) << ','
              << fixedText(t.breadthPx, 3) << ',' << fixedText(t.positionMm.x(), 3) << ','
              << fixedText(t.positionMm.y(), 3) << ',' << fixedText(t.positionMm.z(), 3);
      } else {
        truth << ",,,,,";
      }
      truth << ',' << fixedText(t.visibleFraction, 3) << '\n';
      switches << i << ',' << fixedText(f->timeMs, 3) << ',' << t.tool << ',' << (t.switches[0] ? 1 : 0)
               << ',' << (t.switches[1] ? 1 : 0) << ',' << fixedText(t.jawDeg, 2) << '\n';
    }
  }
  video.release();
  truth.close();
  switches.close();
  if (!truth || !switches) return fail(a.out + ": write failed");
  if (auto st = commit(staged); !st) return fail(st.message());
  std::cout << "sim: " << n << " frames -> " << (frames ? (dir / "frames").string() : videoFile.string())
            << ", " << (dir / "truth.csv").string() << ", " << (dir / "switches.csv").string() << ", "
            << (dir / "camera.yml").string() << '\n';
  return 0;
}

}  // namespace

void registerSim(CLI::App& app, Outcome& outcome) {
  auto args = std::make_shared<SimArgs>();
  auto* sub =
      app.add_subcommand("sim", "Render a motion script with the simulated endoscope, with ground truth");
  sub->add_option("SCRIPT", args->script, "motion script (TOML, docs/SIM.md)")->required();
  sub->add_option("--calibration", args->calibration,
                  "OpenCV FileStorage YAML (default: fx = fy = 500 px per 640 px width, centred)");
  sub->add_option("--tools", args->tools, "tools.toml (colours, diameters)")->required();
  sub->add_option("--out", args->out, "output directory")->required();
  auto* framesFlag =
      sub->add_flag("--frames", args->frames, "write PNG frames (DIR/frames/NNNNNN.png) instead of a video");
  sub->add_option("--codec", args->codec,
                  "mp4v: DIR/video.mp4 (lossy); lossless: DIR/video.mkv in FFV1 where it reads back "
                  "bit-exactly, else PNG frames (stdout says which)")
      ->default_val("mp4v")
      ->check(CLI::IsMember({"mp4v", "lossless"}))
      ->excludes(framesFlag);
  sub->footer("Example: toolsight sim examples/demo/session.toml --tools examples/demo/tools.toml --out out");
  sub->callback([&outcome, args] { outcome.status = runSim(*args); });
}

}  // namespace ts::cli
