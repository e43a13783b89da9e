#include "app/vision/tool_tracker.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <optional>

#include "app/vision/marker_measurement.hpp"
#include "app/vision/marker_model_fit.hpp"
#include "app/vision/tool_occlusion.hpp"

namespace ts::vision {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

// Constant-velocity Kalman filter on the 3D position (state p, v; mm, mm/s).
struct ToolTracker::Track {
  bool initialised = false;
  Vec6 x = Vec6::Zero();
  Mat6 covariance = Mat6::Identity();
  double timeMs = 0;
  int hits = 0, misses = 0, rejects = 0;
  bool visible = false;
  // The position is trusted (TrackerConfig::maxTrustedSigmaRatio): tight after this frame, or
  // confirmed last frame and this frame's measurement agreed with the prediction.
  bool confirmed = false;
  double breadthPx = 0;
  Eigen::Vector3d axis{0, 0, 0};
  cv::Rect window;
  bool seen = false;  // an accepted measurement since construction, the last in lastAcceptedFrame
  std::int64_t lastAcceptedFrame = 0;

  void predict(double dtS, double accel) {
    Mat6 transition = Mat6::Identity();
    transition.block<3, 3>(0, 3) = Eigen::Matrix3d::Identity() * dtS;
    const double q = accel * accel;
    Mat6 processNoise = Mat6::Zero();
    processNoise.block<3, 3>(0, 0) = Eigen::Matrix3d::Identity() * q * std::pow(dtS, 4) / 4;
    processNoise.block<3, 3>(0, 3) = Eigen::Matrix3d::Identity() * q * std::pow(dtS, 3) / 2;
    processNoise.block<3, 3>(3, 0) = processNoise.block<3, 3>(0, 3);
    processNoise.block<3, 3>(3, 3) = Eigen::Matrix3d::Identity() * q * dtS * dtS;
    x = transition * x;
    covariance = transition * covariance * transition.transpose() + processNoise;
  }
};

namespace {

// Measurement noise, mm: grows with depth (breadth noise -> z ~ Z^2).
Eigen::Matrix3d measurementNoise(const Eigen::Vector3d& p, const ToolSpec& spec, double fx) {
  const double z = std::max(p.z(), 5.0);
  // Sized to the measured accuracy on the analytic renderer (docs/TRACKING.md),
  // not to the targets, so that honest measurements are not gated out.
  (void)fx;
  (void)spec;
  const double sxy = 0.1 + 0.003 * z;
  const double sz = 0.1 + 0.01 * z;
  Eigen::Matrix3d r = Eigen::Matrix3d::Zero();
  r(0, 0) = r(1, 1) = sxy * sxy;
  r(2, 2) = sz * sz;
  return r;
}

// The measurement's covariance: the nominal one, inflated where the solve stood on few of the
// edges its scan offered (TrackerConfig::fullEdgeSupport).
Eigen::Matrix3d supportedNoise(const MarkerMeasurement& m, const ToolSpec& spec, double fx,
                               const TrackerConfig& config) {
  const double share = std::clamp(m.edgeSupport / config.fullEdgeSupport, 1e-3, 1.0);
  return measurementNoise(m.positionMm, spec, fx) / (share * share);
}

}  // namespace

bool touchedByNearerTool(const Blob& blob, double depthMm, const ToolState& other, const ToolSpec& otherSpec,
                         const camera::CameraModel& camera, const TrackerConfig& config) {
  if (blob.pixels.empty() || other.axis.squaredNorm() < 0.5 || !(other.positionMm.z() > 0)) return false;
  const Eigen::Vector3d a = other.axis.normalized();
  const double r = 0.5 * otherSpec.diameterMm;
  const cv::Rect near(blob.bbox.x - 1, blob.bbox.y - 1, blob.bbox.width + 2, blob.bbox.height + 2);
  for (double s = -config.occluderTipMm; s <= config.occluderLengthMm; s += config.occluderStepMm) {
    const Eigen::Vector3d p = other.positionMm + s * a;
    if (!(p.z() > 1.0) || p.z() >= depthMm) continue;  // behind the camera, or not in front of the marker
    const Eigen::Vector2d q = camera.project(p);
    const double reach = camera.fx * r / p.z() + config.occluderMarginPx;
    const bool apart = q.x() + reach < near.x || q.x() - reach > near.br().x || q.y() + reach < near.y ||
                       q.y() - reach > near.br().y;
    if (apart) continue;
    for (const cv::Point& b : blob.pixels) {
      if (std::hypot(b.x - q.x(), b.y - q.y()) <= reach) return true;
    }
  }
  return false;
}

int countGlareNear(const cv::Mat& bgr, const Blob& blob, int level, int reach) {
  if (blob.pixels.empty()) return 0;
  const cv::Rect box = cv::Rect(blob.bbox.x - reach, blob.bbox.y - reach, blob.bbox.width + 2 * reach,
                                blob.bbox.height + 2 * reach) &
                       cv::Rect(0, 0, bgr.cols, bgr.rows);
  // The blob's extent along each row and column: a near-white pixel between two blob
  // pixels of its row or column lies in a hole or bite of the strip (glare on it), not
  // beside it (a highlight of the background behind).
  std::vector<int> rowLo(static_cast<std::size_t>(box.height), INT_MAX),
      rowHi(static_cast<std::size_t>(box.height), INT_MIN);
  std::vector<int> colLo(static_cast<std::size_t>(box.width), INT_MAX),
      colHi(static_cast<std::size_t>(box.width), INT_MIN);
  for (const cv::Point& p : blob.pixels) {
    if (!box.contains(p)) continue;
    const auto r = static_cast<std::size_t>(p.y - box.y), c = static_cast<std::size_t>(p.x - box.x);
    rowLo[r] = std::min(rowLo[r], p.x), rowHi[r] = std::max(rowHi[r], p.x);
    colLo[c] = std::min(colLo[c], p.y), colHi[c] = std::max(colHi[c], p.y);
  }
  int count = 0;
  for (int y = box.y; y < box.br().y; ++y) {
    const auto* row = bgr.ptr<cv::Vec3b>(y);
    const auto r = static_cast<std::size_t>(y - box.y);
    for (int x = box.x; x < box.br().x; ++x) {
      const cv::Vec3b px = row[x];
      if (px[0] < level || px[1] < level || px[2] < level) continue;
      const auto c = static_cast<std::size_t>(x - box.x);
      if ((rowLo[r] < x && x < rowHi[r]) || (colLo[c] < y && y < colHi[c])) ++count;
    }
  }
  return count;
}

ToolTracker::ToolTracker(camera::CameraModel camera, std::vector<ToolSpec> tools, TrackerConfig config)
    : camera_(std::move(camera)),
      tools_(std::move(tools)),
      config_(config),
      classifier_(tools_),
      detector_(classifier_, camera_.fovOrFrame(), BlobDetectorOptions{config.minArea, true}),
      tracks_(tools_.size()),
      states_(tools_.size()) {
  for (std::size_t i = 0; i < tools_.size(); ++i) {
    states_[i].tool = tools_[i].name;
    states_[i].toolIndex = static_cast<int>(i);
  }
}

ToolTracker::~ToolTracker() = default;

cv::Rect ToolTracker::lastWindow(int tool) const { return tracks_.at(static_cast<std::size_t>(tool)).window; }

const std::vector<ToolState>& ToolTracker::process(const cv::Mat& bgr, std::int64_t frameIndex,
                                                   double captureTimeMs) {
  const cv::Rect frame(0, 0, bgr.cols, bgr.rows);
  for (std::size_t i = 0; i < tools_.size(); ++i) {
    Track& tr = tracks_[i];
    const ToolSpec& spec = tools_[i];
    const std::uint8_t bit = static_cast<std::uint8_t>(1u << i);
    const bool active = tr.initialised;
    if (active) {
      double dt = (captureTimeMs - tr.timeMs) / 1000.0;
      if (!(dt > 0)) dt = config_.defaultFrameMs / 1000.0;
      tr.predict(dt, config_.accelMmPerS2);
    }
    tr.timeMs = captureTimeMs;

    // Squared Mahalanobis distance of a measured position from the prediction.
    auto innovationWith = [&](const Eigen::Vector3d& z, const Eigen::Matrix3d& measurementNoise) {
      const Eigen::Vector3d nu = z - tr.x.head<3>();
      const Eigen::Matrix3d innovationCov = tr.covariance.block<3, 3>(0, 0) + measurementNoise;
      return nu.dot(innovationCov.ldlt().solve(nu));
    };
    // The gate weighs a measurement by its own (edge-support) covariance. Whether it agrees with
    // the prediction is judged at the nominal covariance: a weakly supported measurement claims
    // less accuracy, which must not make it agree more easily.
    auto innovation = [&](const MarkerMeasurement& m) {
      return innovationWith(m.positionMm, supportedNoise(m, spec, camera_.fx, config_));
    };
    auto agreesWithPrediction = [&](const Eigen::Vector3d& z) {
      return innovationWith(z, measurementNoise(z, spec, camera_.fx)) <= config_.gateChi2;
    };
    // Another tool, measured within nearToolMemoryFrames, whose shaft (in front or behind) comes
    // within nearToolBreadths marker breadths of the blob.
    auto nearAnotherTool = [&](const Blob& blob, double breadthPx) {
      TrackerConfig nearby = config_;
      nearby.occluderMarginPx = config_.nearToolBreadths * breadthPx;
      for (std::size_t j = 0; j < tools_.size(); ++j) {
        const Track& other = tracks_[j];
        if (j == i || !other.seen || frameIndex - other.lastAcceptedFrame > config_.nearToolMemoryFrames)
          continue;
        if (touchedByNearerTool(blob, std::numeric_limits<double>::infinity(), states_[j], tools_[j], camera_,
                                nearby)) {
          return true;
        }
      }
      return false;
    };
    // The least observed fraction of the measured shaft's outline against every other tool seen
    // within nearToolMemoryFrames (TrackerConfig::minObservedOutline).
    auto observedOutline = [&](const MarkerMeasurement& m) {
      const ShaftExtent own{0, config_.observedShaftMm, config_.occluderStepMm};
      const ShaftExtent others{config_.occluderTipMm, config_.occluderLengthMm, config_.occluderStepMm};
      double fraction = 1;
      for (std::size_t j = 0; j < tools_.size(); ++j) {
        const Track& other = tracks_[j];
        if (j == i || !other.seen || frameIndex - other.lastAcceptedFrame > config_.nearToolMemoryFrames)
          continue;
        fraction = std::min(
            fraction, observedOutlineFraction(m.positionMm, m.axis, spec, own, states_[j], tools_[j], others,
                                              config_.outlineMarginBreadths * m.breadthPx, camera_));
      }
      return fraction;
    };
    // The evidence behind a measurement (TrackerConfig::minStrongFit).
    auto strong = [&](const MarkerMeasurement& m, const MarkerModelFit& fit, const Blob& blob) {
      if (fit.coverage < config_.minStrongFit || fit.explained < config_.minStrongFit) return false;
      if (std::abs(m.stripWidthMm - spec.markerWidthMm) >
          config_.maxStrongStripWidthError * spec.markerWidthMm)
        return false;
      return m.edgeSupport >= config_.minStrongEdgeSupport || !nearAnotherTool(blob, m.breadthPx);
    };
    // Search: the window around the prediction, then the full frame. Each candidate's
    // measurement is judged by the strip model projected at its pose (fitMarkerModel).
    std::optional<MarkerMeasurement> meas;
    MarkerModelFit measFit;
    bool measStrong = false;
    std::uint32_t doubt = 0;  // why candidates were refused: Glare, Partial, Occluded
    auto search = [&](cv::Rect window) {
      tr.window = window & frame;
      detector_.detect(bgr, tr.window, bit, blobs_);
      const Eigen::Vector2d predicted = active ? camera_.project(tr.x.head<3>()) : Eigen::Vector2d(0, 0);
      std::vector<const Blob*> cands;
      for (const Blob& b : blobs_) {
        if (b.tool != static_cast<int>(i) || b.touchesFovEdge || b.area < config_.minArea) continue;
        if (b.elongation > config_.maxElongation) continue;
        cands.push_back(&b);
      }
      std::sort(cands.begin(), cands.end(), [&](const Blob* a, const Blob* b) {
        if (active) {
          const double da = std::hypot(a->centroid.x - predicted.x(), a->centroid.y - predicted.y());
          const double db = std::hypot(b->centroid.x - predicted.x(), b->centroid.y - predicted.y());
          return da < db;
        }
        return a->area > b->area;
      });
      for (std::size_t k = 0; k < cands.size() && k < 3; ++k) {
        const int reach = 2 + static_cast<int>(config_.glareReach * cands[k]->breadth);
        if (countGlareNear(bgr, *cands[k], config_.glareLevel, reach) >= config_.glareMinPx) {
          doubt |= flagBit(TrackFlag::Glare);
          continue;
        }
        MarkerMeasurement m = measureMarker(bgr, *cands[k], spec, camera_);
        if (!m.ok || m.confidence < config_.minConfidence || !(m.positionMm.z() > 0)) continue;
        const MarkerModelFit fit = fitMarkerModel(*cands[k], m.positionMm, m.axis, spec, camera_);
        if (!fit.tipInBlob || fit.explained < config_.minExplained) {
          doubt |= flagBit(TrackFlag::Occluded);
          continue;
        }
        if (fit.coverage < (m.retried ? config_.minRetriedCoverage : config_.minCoverage)) {
          doubt |= flagBit(TrackFlag::Partial);
          continue;
        }
        // A nearer tool's shaft touching the blob may have cut it (its silhouettes then are not the
        // shaft's, and a cut strip looks like a whole one further away): such a measurement is taken
        // where it agrees with the live track's prediction, or starts a track when it is strong and
        // its shaft's breadth is observed clear of the other tools (minObservedOutline). Tools before
        // this one are seen in this frame's states, those after it in the last frame's.
        bool touched = false;
        for (std::size_t j = 0; j < tools_.size() && !touched; ++j) {
          if (j != i && tracks_[j].initialised) {
            touched =
                touchedByNearerTool(*cands[k], m.positionMm.z(), states_[j], tools_[j], camera_, config_);
          }
        }
        const bool isStrong = strong(m, fit, *cands[k]);
        const bool startsObserved = touched && !active && !config_.stills && isStrong &&
                                    observedOutline(m) >= config_.minObservedOutline;
        if (touched && !(active && !config_.stills && agreesWithPrediction(m.positionMm)) &&
            !startsObserved) {
          doubt |= flagBit(TrackFlag::Occluded);
          continue;
        }
        meas = m;
        measFit = fit;
        measStrong = isStrong;
        return;
      }
    };
    if (active && tr.x(2) > 0) {
      const Eigen::Vector2d c = camera_.project(tr.x.head<3>());
      const Eigen::Vector3d vPx =
          tr.x.tail<3>() * (camera_.fx / std::max(tr.x(2), 5.0)) * (config_.defaultFrameMs / 1000.0);
      const double half = std::max<double>(config_.roiMinHalfPx, config_.roiScale * tr.breadthPx) +
                          std::hypot(vPx.x(), vPx.y());
      if (std::isfinite(c.x()) && std::isfinite(c.y())) {
        search(cv::Rect(static_cast<int>(c.x() - half), static_cast<int>(c.y() - half),
                        static_cast<int>(2 * half + 1), static_cast<int>(2 * half + 1)));
      }
    }
    if (!meas) search(frame);

    // Update with gating. A measurement far outside the gate restarts the track at once
    // when the model explains it well (a fast move or a jump is not a reason to lose the tool).
    // started: the track (re)starts on this measurement (an acquisition or a restart).
    bool accepted = false, restarted = false, started = false, agrees = false;
    auto restartAt = [&](const Eigen::Vector3d& z, const Eigen::Matrix3d& measurementNoise) {
      tr.x.head<3>() = z;
      tr.x.tail<3>().setZero();
      tr.covariance = Mat6::Zero();
      tr.covariance.block<3, 3>(0, 0) = measurementNoise;
      tr.covariance.block<3, 3>(3, 3) =
          Eigen::Matrix3d::Identity() * config_.startSpeedMmPerS * config_.startSpeedMmPerS;
      tr.initialised = true;
      tr.rejects = 0;
    };
    if (meas) {
      const Eigen::Vector3d z = meas->positionMm;
      const Eigen::Matrix3d measurementNoise = supportedNoise(*meas, spec, camera_.fx, config_);
      if (!tr.initialised || config_.stills) {
        restartAt(z, measurementNoise);
        accepted = started = true;
      } else {
        const Eigen::Vector3d nu = z - tr.x.head<3>();
        if (innovation(*meas) <= config_.gateChi2) {
          // Every measurement is weighed by its own covariance: a weakly supported one barely
          // moves the track, even where it agrees with the prediction.
          agrees = agreesWithPrediction(z);
          const Eigen::Matrix3d innovationCov = tr.covariance.block<3, 3>(0, 0) + measurementNoise;
          const Eigen::Matrix<double, 6, 3> gain = tr.covariance.block<6, 3>(0, 0) * innovationCov.inverse();
          tr.x += gain * nu;
          tr.covariance = (Mat6::Identity() - gain * Eigen::Matrix<double, 3, 6>::Identity()) * tr.covariance;
          tr.rejects = 0;
          accepted = true;
        } else if (measFit.score() >= config_.restartScore || ++tr.rejects >= config_.rejectsToReset) {
          restartAt(z, measurementNoise);
          accepted = restarted = started = true;
        }
      }
    }
    // Trusted: a strong measurement that (re)started the track tight, or agrees with the prediction
    // of a track that is tight or was trusted (TrackerConfig::maxTrustedSigmaRatio).
    bool trustedNow = false;
    if (accepted && !config_.stills) {
      const double nominalZ = std::sqrt(measurementNoise(tr.x.head<3>(), spec, camera_.fx)(2, 2));
      const bool tight = std::sqrt(tr.covariance(2, 2)) <= config_.maxTrustedSigmaRatio * nominalZ;
      trustedNow = measStrong && (started ? tight : agrees && (tight || tr.confirmed));
    }
    tr.confirmed = trustedNow;
    if (accepted) {
      ++tr.hits;
      tr.misses = 0;
      tr.breadthPx = meas->breadthPx;
      tr.axis = meas->axis;
      tr.seen = true;
      tr.lastAcceptedFrame = frameIndex;
    } else {
      ++tr.misses;
      tr.hits = 0;
    }
    if (config_.stills) {
      tr.visible = accepted;
    } else {
      if (!tr.visible && (tr.hits >= config_.hitsToAcquire || (started && trustedNow))) tr.visible = true;
      if (tr.visible && tr.misses >= config_.missesToLose) tr.visible = false;
    }
    if (!tr.visible && tr.misses >= config_.missesToLose) {
      tr.initialised = false;  // re-acquire from scratch, full frame
      tr.rejects = 0;
    }
    if (config_.stills && !accepted) tr.initialised = false;

    ToolState& st = states_[i];
    st.visible = tr.visible;
    st.measured = accepted;
    st.frameIndex = frameIndex;
    st.captureTimeMs = captureTimeMs;
    st.flags = accepted ? 0u : doubt;
    if (restarted) st.flags |= flagBit(TrackFlag::Restarted);
    if (accepted && !config_.stills && !trustedNow) st.flags |= flagBit(TrackFlag::Uncertain);
    st.confidence = accepted ? measFit.score() : 0.0;
    if (tr.initialised) {
      if (!accepted) st.flags |= flagBit(TrackFlag::Predicted);
      st.positionMm = tr.x.head<3>();
      st.velocityMmPerS = tr.x.tail<3>();
      st.pixel = accepted ? meas->pixel : camera_.project(st.positionMm);
      st.breadthPx = tr.breadthPx;
      st.axis = tr.axis;
    }
  }
  return states_;
}

}  // namespace ts::vision
