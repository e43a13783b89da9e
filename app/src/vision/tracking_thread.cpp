#include "app/vision/tracking_thread.hpp"

#include <chrono>

namespace ts::vision {

void extrapolateTo(const TrackedFrame& measured, const TrackedFrame& newer, const camera::CameraModel& camera,
                   TrackedFrame& out) {
  out.bgr = newer.bgr;
  out.index = newer.index;
  out.timeMs = newer.timeMs;
  out.capturedAtMs = newer.capturedAtMs;
  out.trackedAtMs = measured.trackedAtMs;
  out.states = measured.states;
  const double dtS = (newer.timeMs - measured.timeMs) / 1000.0;
  if (dtS <= 0) return;
  for (ToolState& s : out.states) {
    if (!s.visible) continue;
    s.positionMm += s.velocityMmPerS * dtS;
    if (s.positionMm.z() > 0) s.pixel = camera.project(s.positionMm);
  }
}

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

void TrackingThread::submit(cv::Mat bgr, std::int64_t frameIndex, double captureTimeMs, double capturedAtMs) {
  {
    std::lock_guard lock(mutex_);
    if (pending_) ++dropped_;
    pending_ = Pending{std::move(bgr), frameIndex, captureTimeMs, capturedAtMs};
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

bool TrackingThread::takeNewer(std::int64_t afterIndex, int timeoutMs, TrackedFrame& out) {
  std::unique_lock lock(mutex_);
  if (!cv_.wait_for(lock, std::chrono::milliseconds(timeoutMs),
                    [&] { return stop_ || (!newestTaken_ && newest_.index > afterIndex); }))
    return false;
  if (newestTaken_ || newest_.index <= afterIndex) return false;
  out = newest_;  // shares the image (cv::Mat is reference-counted); the states are copied
  newestTaken_ = true;
  return true;
}

std::int64_t TrackingThread::droppedUntaken() const {
  std::lock_guard lock(mutex_);
  return droppedUntaken_;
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
    const auto trackedAt = std::chrono::steady_clock::now().time_since_epoch();
    {
      std::lock_guard lock(mutex_);
      latest_ = states;
      latestIndex_ = job.index;
      if (!newestTaken_) ++droppedUntaken_;
      newest_.bgr = std::move(job.bgr);
      newest_.index = job.index;
      newest_.timeMs = job.timeMs;
      newest_.capturedAtMs = job.capturedAtMs;
      newest_.trackedAtMs = std::chrono::duration<double, std::milli>(trackedAt).count();
      newest_.states = states;
      newestTaken_ = false;
    }
    cv_.notify_all();
  }
}

}  // namespace ts::vision
