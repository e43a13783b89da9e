#pragma once
// The tracker on its own thread, for the viewer: frames in, latest ToolStates
// out. Thread-safe; a frame submitted while the previous one is still waiting
// replaces it (stale frames are dropped, never queued).
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <thread>
#include <vector>

#include "app/vision/tool_tracker.hpp"

namespace ts::vision {

// A processed frame: the image, its stamps and the states measured on it, handed on
// together so that the overlay is drawn on the frame it was measured on.
struct TrackedFrame {
  cv::Mat bgr;
  std::int64_t index = -1;
  double timeMs = 0;        // stream time of the frame
  double capturedAtMs = 0;  // steady-clock capture stamp (latency origin)
  double trackedAtMs = 0;   // steady clock when the tracker finished it
  std::vector<ToolState> states;
};

// `view --predict`: the states measured on `measured`, carried to the newer
// frame `newer` (its image, index and stamps; its states are ignored) with
// each visible state's filter velocity: position += velocity · Δt, the pixel
// the camera's projection of the moved position. Flags, confidence and the
// rest are those of the measurement. Δt <= 0: the states as measured.
// Written into `out`, whose storage is reused (the display calls it per frame).
void extrapolateTo(const TrackedFrame& measured, const TrackedFrame& newer, const camera::CameraModel& camera,
                   TrackedFrame& out);

class TrackingThread {
 public:
  explicit TrackingThread(std::unique_ptr<ToolTracker> tracker);
  ~TrackingThread();  // stops and joins
  TrackingThread(const TrackingThread&) = delete;
  TrackingThread& operator=(const TrackingThread&) = delete;

  // The frame is shared, not copied: the caller must not write to it afterwards.
  void submit(cv::Mat bgr, std::int64_t frameIndex, double captureTimeMs, double capturedAtMs = 0);
  // States of the newest processed frame (empty before the first).
  [[nodiscard]] std::vector<ToolState> latest() const;
  // Blocks until a frame with index >= frameIndex has been processed (tests, CLI).
  bool waitFor(std::int64_t frameIndex, int timeoutMs) const;
  // Waits up to timeoutMs for a processed frame newer than `afterIndex`; true when `out`
  // was filled with the newest one. A processed frame replaced before anyone took it
  // counts as dropped at the consumer (droppedUntaken).
  bool takeNewer(std::int64_t afterIndex, int timeoutMs, TrackedFrame& out);
  // Frames replaced at the tracker's input before it got to them.
  [[nodiscard]] std::int64_t droppedFrames() const;
  [[nodiscard]] std::int64_t droppedUntaken() const;
  void stop();

 private:
  struct Pending {
    cv::Mat bgr;
    std::int64_t index = 0;
    double timeMs = 0;
    double capturedAtMs = 0;
  };
  void run();

  std::unique_ptr<ToolTracker> tracker_;
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  std::optional<Pending> pending_;
  std::vector<ToolState> latest_;
  std::int64_t latestIndex_ = -1;
  std::int64_t dropped_ = 0;
  TrackedFrame newest_;
  bool newestTaken_ = true;
  std::int64_t droppedUntaken_ = 0;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace ts::vision
