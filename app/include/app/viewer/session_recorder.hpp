#pragma once
// `toolsight view --record DIR` (docs/VIEWER.md, "Record and replay"): what a
// replay needs to rerun the session exactly. Per shown frame: the image,
// losslessly (FFV1 in DIR/frames.mkv when this OpenCV writes it bit-exactly,
// else DIR/frames/NNNNNN.png), its capture stamp (frames.csv) and the switch
// state the viewer used on it (switch.csv). The session log as events.jsonl. Once: the effective
// configuration (config.toml, the --print-config form, with the camera the viewer used as camera.yml, the
// tools spec copied as tools.toml and every key applied as a scripted [[run.key]]) and recording.toml (the
// source's name and rate). Everything is written to DIR.part and renamed to DIR by finish(); an existing DIR
// is never overwritten.
#include <filesystem>
#include <fstream>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <opencv2/videoio.hpp>
#include <string>

#include "app/camera/camera_model.hpp"
#include "app/interaction/frame_input.hpp"
#include "app/viewer/viewer_config.hpp"
#include "core/atomic_file.hpp"

namespace ts::viewer {

struct RecordingFiles {
  static constexpr const char* kConfig = "config.toml";
  static constexpr const char* kManifest = "recording.toml";
  static constexpr const char* kSwitch = "switch.csv";  // "index,t_ms,button1,button2,link"
  static constexpr const char* kCamera = "camera.yml";
  static constexpr const char* kTools = "tools.toml";
  static constexpr const char* kEvents = "events.jsonl";  // the session log (docs/EVENTS.md)
};

// What the session was recorded from, besides the configuration (recording.toml).
struct RecordingManifest {
  std::string source;  // the session's SOURCE, logged again as session_started.source by the replay
  double fps = 30;     // the source's nominal rate (session_started.fps)
  std::int64_t frames = 0;
  std::string video;  // "ffv1" or "png"
};

class SessionRecorder {
 public:
  // Refuses an existing `dir`; copies the tools spec and writes the camera at once.
  // sourceName and fps: what session_started logs as the source and its rate.
  static Result<std::unique_ptr<SessionRecorder>> create(const std::filesystem::path& dir,
                                                         const ViewerConfig& config,
                                                         const camera::CameraModel& camera,
                                                         const std::string& sourceName, double fps);
  SessionRecorder(const SessionRecorder&) = delete;
  SessionRecorder& operator=(const SessionRecorder&) = delete;
  ~SessionRecorder();  // without finish(): DIR.part is removed

  // One shown frame, in stream order, with the switch state used on it.
  Status frame(const cv::Mat& bgr, std::int64_t index, double timeMs, const interaction::SwitchState& sw);
  // A key applied at stream time tS (typed or scripted): replayed as [[run.key]].
  void key(const std::string& name, double tS);
  // Where the session log goes when no --events file is named (inside DIR.part).
  [[nodiscard]] std::filesystem::path sessionLogPath() const {
    return staged_.tmp() / RecordingFiles::kEvents;
  }
  // Writes config.toml and recording.toml, copies the finished session log
  // (`eventsFile`; empty: it was written at sessionLogPath()) and renames DIR.part to DIR.
  Status finish(const std::filesystem::path& eventsFile);
  [[nodiscard]] const std::filesystem::path& dir() const { return staged_.final(); }

 private:
  explicit SessionRecorder(StagedFile staged) : staged_(std::move(staged)) {}
  Status writeFrame(const cv::Mat& bgr);
  StagedFile staged_;
  ViewerConfig config_;  // as stored: relative camera and tools, outputs cleared, keys as applied
  RecordingManifest manifest_;
  std::ofstream stamps_, switches_;
  cv::VideoWriter video_;
  bool ffv1_ = false;
};

// The folder a recording would be written to ("rec/" names rec), or an error
// when it exists: checked by validate() before a session starts, and again by create().
Result<std::filesystem::path> recordingTarget(const std::filesystem::path& dir);

}  // namespace ts::viewer
