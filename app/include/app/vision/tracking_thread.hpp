#pragma once
// The tracker on its own thread, for the viewer: frames in, latest ToolStates
// out. Thread-safe; a frame submitted while the previous one is still waiting
// replaces it (stale frames are dropped, never queued).
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "app/vision/tool_tracker.hpp"

namespace ts::vision {

class TrackingThread {
 public:
  explicit TrackingThread(std::unique_ptr<ToolTracker> tracker);
  ~TrackingThread();  // stops and joins
  TrackingThread(const TrackingThread&) = delete;
  TrackingThread& operator=(const TrackingThread&) = delete;

  // The frame is shared, not copied: the caller must not write to it afterwards.
  void submit(cv::Mat bgr, std::int64_t frameIndex, double captureTimeMs);
  // States of the newest processed frame (empty before the first).
  [[nodiscard]] std::vector<ToolState> latest() const;
  // Blocks until a frame with index >= frameIndex has been processed (tests, CLI).
  bool waitFor(std::int64_t frameIndex, int timeoutMs) const;
  [[nodiscard]] std::int64_t droppedFrames() const;
  void stop();

 private:
  struct Pending {
    cv::Mat bgr;
    std::int64_t index = 0;
    double timeMs = 0;
  };
  void run();

  std::unique_ptr<ToolTracker> tracker_;
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  std::optional<Pending> pending_;
  std::vector<ToolState> latest_;
  std::int64_t latestIndex_ = -1;
  std::int64_t dropped_ = 0;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace ts::vision
