// toolsight track INPUT --calibration cam.yml --tools tools.toml [--out track.csv] [--overlay video.mp4]
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "app/camera/camera_file.hpp"
#include "app/cli.hpp"
#include "app/cli_flags.hpp"
#include "app/frames/frame_source.hpp"
#include "app/viewer/overlay_video.hpp"
#include "app/vision/tool_tracker.hpp"
#include "core/atomic_file.hpp"
#include "core/log.hpp"
#include "core/number_text.hpp"
#include "core/output_guard.hpp"
#include "core/progress.hpp"

namespace ts::cli {

namespace {

namespace fs = std::filesystem;
namespace tv = ts::vision;

struct TrackArgs {
  std::string input, calibration, tools, out, overlay;
  double fps = 30;
  std::int64_t maxFrames = -1;
  bool stills = false;
};

// --out: a CSV file; --overlay: an mp4v video (or, without the codec, the PNG
// folder of its name less the extension). Never one of the inputs; folders are created.
Status checkOutput(const TrackArgs& a) {
  const std::vector<NamedInput> inputs = {
      {"INPUT", a.input}, {"--calibration", a.calibration}, {"--tools", a.tools}};
  if (!a.out.empty()) {
    if (auto st = refuseOutputThatIsInput(a.out, inputs); !st) return st;
    if (auto st = requireOutputExtension(a.out, {".csv"}, "CSV"); !st) return st;
    if (auto st = prepareFileOutput(a.out); !st) return st;
  }
  if (!a.overlay.empty()) {
    if (auto st = refuseOutputsThatAreInputs({a.overlay, viewer::overlayFramesFolder(a.overlay)}, inputs);
        !st)
      return st;
    if (auto st = requireOutputExtension(a.overlay, {".mp4"}, "an MPEG-4 video (mp4v)"); !st) return st;
    if (auto st = prepareFileOutput(a.overlay); !st) return st;
  }
  return {};
}

int runTrack(const TrackArgs& a) {
  if (auto st = checkOutput(a); !st) return fail(st.message());
  auto cam = camera::loadCameraModel(a.calibration);
  if (!cam) return fail(cam.message());
  auto tools = tv::loadToolSpecs(a.tools);
  if (!tools) return fail(tools.message());
  frames::SourceOptions options;
  options.fps = a.fps;
  auto opened = frames::openFrameSource(a.input, options);
  if (!opened) return fail(opened.message());
  frames::FrameSource& src = **opened;
  tv::TrackerConfig config;
  config.stills = a.stills;
  tv::ToolTracker tracker(*cam, *tools, config);
  std::unique_ptr<viewer::OverlayVideo> overlay;  // removes its temporaries on every early return
  if (!a.overlay.empty()) {
    auto o = viewer::OverlayVideo::open(a.overlay, *cam, src.fps() > 0 ? src.fps() : a.fps);
    if (!o) return fail(o.message());
    overlay = std::move(*o);
  }

  std::optional<StagedFile> staged;  // removes its temporary on every early return
  if (!a.out.empty()) staged.emplace(a.out);
  const fs::path tmpPath = staged ? staged->tmp() : fs::path();
  std::ofstream file;
  if (!a.out.empty()) {
    file.open(tmpPath, std::ios::binary | std::ios::trunc);
    if (!file) return fail(a.out + ": cannot be written");
  }
  std::ostream& os = a.out.empty() ? std::cout : static_cast<std::ostream&>(file);
  os << "frame,t_ms,tool,visible,u,v,breadth_px,x_mm,y_mm,z_mm,confidence,flags\n";
  frames::Frame f;
  std::int64_t processed = 0;
  Progress progress("track", a.maxFrames > 0 ? a.maxFrames : src.frameCount());
  while (a.maxFrames < 0 || processed < a.maxFrames) {
    auto more = src.next(f);
    if (!more) {
      if (!a.out.empty()) {
        file.close();
        fs::remove(tmpPath);
      }
      return fail(more.message());
    }
    if (!*more) break;
    const cv::Mat& frame = f.bgr;
    const std::int64_t index = f.index;
    const double t = f.timeMs;
    if (frame.cols != cam->width || frame.rows != cam->height) {
      if (!a.out.empty()) {
        file.close();
        fs::remove(tmpPath);
      }
      return fail(a.input + ": frame " + std::to_string(index) + " is " + std::to_string(frame.cols) + "x" +
                  std::to_string(frame.rows) + ", the calibration is " + std::to_string(cam->width) + "x" +
                  std::to_string(cam->height));
    }
    const std::vector<tv::ToolState> states = tracker.process(frame, index, t);
    if (overlay)
      if (auto st = overlay->frame(frame, states); !st) {
        if (!a.out.empty()) {
          file.close();
          fs::remove(tmpPath);
        }
        return fail(st.message());
      }
    for (const tv::ToolState& s : states) {
      // visible: a trusted measurement; a coasting prediction has its fields with the flag `predicted`.
      os << index << ',' << fixedText(t, 3) << ',' << s.tool << ',' << (s.trusted() ? 1 : 0) << ',';
      if (s.visible) {
        os << fixedText(s.pixel.x(), 3) << ',' << fixedText(s.pixel.y(), 3) << ','
           << fixedText(s.breadthPx, 3) << ',' << fixedText(s.positionMm.x(), 3) << ','
           << fixedText(s.positionMm.y(), 3) << ',' << fixedText(s.positionMm.z(), 3);
      } else {
        os << ",,,,,";
      }
      os << ',' << fixedText(s.confidence, 3) << ',' << tv::flagNames(s.flags) << '\n';
    }
    ++processed;
    progress.update(processed);
  }
  if (processed == 0) {
    if (!a.out.empty()) {
      file.close();
      fs::remove(tmpPath);
    }
    return fail(a.input + ": no readable frames");
  }
  if (overlay) {
    if (auto st = overlay->finish(); !st) return fail(st.message());
    log::info("track: overlay -> " + overlay->describe());
  }
  if (!a.out.empty()) {
    file.close();
    if (!file) return fail(a.out + ": write failed");
    if (auto st = staged->commit(); !st) return fail(st.message());
  }
  log::info("track: " + std::to_string(processed) + " frames");
  return 0;
}

}  // namespace

void registerTrack(CLI::App& app, Outcome& outcome) {
  auto args = std::make_shared<TrackArgs>();
  auto* sub =
      app.add_subcommand("track", "Track the colour-marked tools in a video, image directory or camera");
  sub->add_option("INPUT", args->input,
                  "video file, directory of images (sorted by name), cam:N or /dev/videoN")
      ->required();
  sub->add_option("--calibration", args->calibration,
                  "OpenCV FileStorage YAML (camera_matrix, distortion_coefficients)")
      ->required();
  sub->add_option("--tools", args->tools, "tools.toml")->required();
  sub->add_option("--out", args->out, "CSV output (default: stdout)");
  sub->add_option("--overlay", args->overlay,
                  "also write the frames with the tracked markers, shaft lines, depth and confidence drawn "
                  "(mp4v video; PNG frames in its name less .mp4 where the codec is missing)");
  sub->add_option("--fps", args->fps, "frame rate for image directories (t_ms)")
      ->default_val(30.0)
      ->check(positiveNumber(1000));
  sub->add_option("--max-frames", args->maxFrames, "stop after this many frames (default: all)")
      ->check(wholeNumber(1));  // an int64
  sub->add_flag("--stills", args->stills,
                "measure every frame on its own (no filter, no hysteresis): still-image protocols");
  sub->footer(
      "Example: toolsight track out/video.mp4 --calibration examples/calibration.yml --tools "
      "examples/demo/tools.toml --out track.csv");
  sub->callback([&outcome, args] { outcome.status = runTrack(*args); });
}

}  // namespace ts::cli
