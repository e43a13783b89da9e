#include "app/vision/tracking_thread.hpp"

#include <chrono>

namespace ts::vision {

TrackingThread::TrackingThread(std::unique_ptr<ToolTracker> tracker)
    : tracker_(std::move(tracker)), thread_([this] { run(); }) {}

TrackingThread::~TrackingThread() { stop(); }

void TrackingThread::stop() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void TrackingThread::submit(cv::Mat bgr, std::int64_t frameIndex, double captureTimeMs) {
  {
    std::lock_guard lock(mutex_);
    if (pending_) ++dropped_;
    pending_ = Pending{std::move(bgr), frameIndex, captureTimeMs};
  }
  cv_.notify_all();
}

std::vector<ToolState> TrackingThread::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

bool TrackingThread::waitFor(std::int64_t frameIndex, int timeoutMs) const {
  std::unique_lock lock(mutex_);
  return cv_.wait_for(lock, std::chrono::milliseconds(timeoutMs), [&] { return latestIndex_ >= frameIndex; });
}

std::int64_t TrackingThread::droppedFrames() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}

void TrackingThread::run() {
  for (;;) {
    Pending job;
    {
      std::unique_lock lock(mutex_);
      cv_.wait(lock, [&] { return stop_ || pending_.has_value(); });
      if (stop_) return;
      job = std::move(*pending_);
      pending_.reset();
    }
    const std::vector<ToolState>& states = tracker_->process(job.bgr, job.index, job.timeMs);
    {
      std::lock_guard lock(mutex_);
      latest_ = states;
      latestIndex_ = job.index;
    }
    cv_.notify_all();
  }
}

}  // namespace ts::vision
