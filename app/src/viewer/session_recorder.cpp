#include "app/viewer/session_recorder.hpp"

#include <toml++/toml.h>

#include <opencv2/core/persistence.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "app/camera/camera_file.hpp"
#include "app/frames/lossless_video.hpp"
#include "app/frames/recording_source.hpp"
#include "core/number_text.hpp"

namespace ts::viewer {

namespace fs = std::filesystem;
using frames::RecordingLayout;

namespace {

// A path the replay can open from any folder: schemes ("phantom:ct") are kept.
std::string absoluteInput(const std::string& p) {
  if (p.empty() || p.find(':') != std::string::npos) return p;
  std::error_code ec;
  const fs::path a = fs::absolute(p, ec);
  return ec ? p : a.lexically_normal().string();
}

}  // namespace

Result<fs::path> recordingTarget(const fs::path& dirIn) {
  fs::path dir = dirIn.lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();
  std::error_code ec;
  if (fs::exists(dir, ec))
    return makeError("--record: " + dir.string() + ": already exists (a recording is never overwritten)");
  return dir;
}

Result<std::unique_ptr<SessionRecorder>> SessionRecorder::create(const fs::path& dirIn,
                                                                 const ViewerConfig& config,
                                                                 const camera::CameraModel& camera,
                                                                 const std::string& sourceName, double fps) {
  auto target = recordingTarget(dirIn);
  if (!target) return target.error();
  const fs::path dir = *target;
  std::error_code ec;
  StagedFile staged(dir);
  fs::remove_all(staged.tmp(), ec);  // what a crashed session left
  if (dir.has_parent_path()) fs::create_directories(dir.parent_path(), ec);
  if (!fs::create_directory(staged.tmp(), ec))
    return makeError("--record: " + staged.tmp().string() + ": cannot be created (" + ec.message() + ")");
  auto r = std::unique_ptr<SessionRecorder>(new SessionRecorder(std::move(staged)));
  const fs::path tmp = r->staged_.tmp();
  r->ffv1_ = frames::ffv1IsLossless(tmp);
  if (!r->ffv1_) fs::create_directory(tmp / RecordingLayout::kPngFolder, ec);
  if (ec) return makeError("--record: " + tmp.string() + ": " + ec.message());
  if (!fs::copy_file(config.tools, tmp / RecordingFiles::kTools, ec))
    return makeError(config.tools + ": cannot be copied into the recording (" + ec.message() + ")");
  if (auto st = camera::saveCameraModel(camera, tmp / RecordingFiles::kCamera); !st) return st.error();
  r->stamps_.open(tmp / RecordingLayout::kStamps, std::ios::binary);
  r->switches_.open(tmp / RecordingFiles::kSwitch, std::ios::binary);
  if (!r->stamps_ || !r->switches_) return makeError("--record: " + tmp.string() + ": cannot be written");
  r->stamps_ << "index,t_ms\n";
  r->switches_ << "index,t_ms,button1,button2,link\n";

  ViewerConfig& c = r->config_;
  c = config;
  c.calibration = RecordingFiles::kCamera;
  c.tools = RecordingFiles::kTools;
  c.scans = absoluteInput(config.scans);
  c.volume = absoluteInput(config.volume);
  c.switchSource = "auto";  // the replay's switch is switch.csv
  c.out.clear();            // outputs are the replay's own (flags)
  c.events.clear();
  c.record.clear();
  c.keys.clear();  // refilled with the keys as applied
  r->manifest_.source = sourceName;
  r->manifest_.fps = fps;
  r->manifest_.video = r->ffv1_ ? "ffv1" : "png";
  return r;
}

SessionRecorder::~SessionRecorder() {
  video_.release();
  stamps_.close();
  switches_.close();
}  // staged_ removes DIR.part unless committed

Status SessionRecorder::writeFrame(const cv::Mat& bgr) {
  if (ffv1_) {
    if (!video_.isOpened() &&
        !frames::openFfv1Writer(video_, staged_.tmp() / RecordingLayout::kVideo, manifest_.fps, bgr.size()))
      return makeError("--record: " + dir().string() + ": the FFV1 writer cannot be opened");
    video_.write(bgr);
    return {};
  }
  const fs::path p = frames::recordedPngPath(staged_.tmp(), manifest_.frames);
  if (!cv::imwrite(p.string(), bgr)) return makeError("--record: " + p.string() + ": cannot be written");
  return {};
}

Status SessionRecorder::frame(const cv::Mat& bgr, std::int64_t index, double timeMs,
                              const interaction::SwitchState& sw) {
  if (auto st = writeFrame(bgr); !st) return st;
  const std::string stamp = frames::formatStampLine({index, timeMs});
  stamps_ << stamp << '\n';
  switches_ << stamp << ',' << int(sw.button1) << ',' << int(sw.button2) << ',' << int(sw.linkOk) << '\n';
  ++manifest_.frames;
  if (!stamps_ || !switches_) return makeError("--record: " + dir().string() + ": write failed");
  return {};
}

void SessionRecorder::key(const std::string& name, double tS) { config_.keys.push_back({tS, name}); }

Status SessionRecorder::finish(const fs::path& eventsFile) {
  video_.release();
  stamps_.close();
  switches_.close();
  if (!stamps_ || !switches_) return makeError("--record: " + dir().string() + ": write failed");
  std::ostringstream m;
  auto q = [](const std::string& s) {
    std::ostringstream os;
    os << toml::value<std::string>(s);
    return os.str();
  };
  m << "# toolsight view --record (docs/VIEWER.md): replay with toolsight view --replay DIR\n"
    << "format = 1\nsource = " << q(manifest_.source) << "\nfps = " << roundTripText(manifest_.fps)
    << "\nframes = " << manifest_.frames << "\nvideo = " << q(manifest_.video) << "\n";
  for (const auto& [name, text] :
       {std::pair{RecordingFiles::kManifest, m.str()}, std::pair{RecordingFiles::kConfig, toToml(config_)}}) {
    std::ofstream f(staged_.tmp() / name, std::ios::binary);
    f << text;
    f.close();
    if (!f) return makeError("--record: " + (dir() / name).string() + ": write failed");
  }
  std::error_code ec;
  if (!eventsFile.empty() && !fs::copy_file(eventsFile, sessionLogPath(), ec))
    return makeError("--record: " + eventsFile.string() + ": cannot be copied into the recording (" +
                     ec.message() + ")");
  return staged_.commit();
}

}  // namespace ts::viewer
