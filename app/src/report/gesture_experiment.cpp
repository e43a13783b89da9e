// Runs `toolsight report gestures`: renders, tracks, trains, validates.
#include "app/report/gesture_experiment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "app/interaction/gesture_mode.hpp"
#include "app/report/ordinary_motion.hpp"
#include "app/report/strip_blob_observation.hpp"
#include "app/sim/simulator.hpp"
#include "app/vision/tool_tracker.hpp"
#include "core/progress.hpp"

namespace ts::report {

namespace {

using interaction::ToolGesture;
constexpr double kGestureHoldS = 1.0;    // each pose owns one second of its script
constexpr double kGestureSampleS = 0.5;  // rendered in the middle of it
constexpr double kAxisProbeMm =
    20.0;  // the shaft's image direction: the tip and a point this far up the axis
// The scale along the shaft: over the jaws, from the strip centre to the jaw end (13 mm
// ahead, sim::ToolGeometry), where the pair gestures' crossings lie; the shaft recedes
// from the lens ahead of the tip, so a scale taken up the axis would read them short.
constexpr double kJawScaleProbeMm = 13.0;
constexpr double kFovRadiusFrac = 0.48;  // sim::SceneOptions' default FOV

camera::CameraModel experimentCamera(const GestureExperimentOptions& o) {
  camera::CameraModel cam = camera::defaultCamera(o.width, o.height);
  cam.fov = camera::FovCircle{cam.cx, cam.cy, kFovRadiusFrac * std::min(o.width, o.height)};
  return cam;
}

sim::MotionScript baseScript(const GestureExperimentOptions& o, std::uint32_t seed, double durationS) {
  sim::MotionScript s;
  s.source = "report gestures";
  s.width = o.width;
  s.height = o.height;
  s.fps = 30;
  s.durationS = durationS;
  s.scene.noiseSigma = o.noiseSigma;
  s.scene.seed = seed;
  for (const vision::ToolSpec& t : gestureTools()) s.tools.push_back(sim::ToolTrack{t.name, {}});
  return s;
}

interaction::ToolObservation observe(const vision::ToolState& st, const cv::Mat& image,
                                     const camera::CameraModel& cam, const vision::JawSpreadParams& jaw) {
  interaction::ToolObservation o;
  if (!st.trusted() || st.axis.squaredNorm() < 0.5) return o;
  const Eigen::Vector2d d = cam.project(st.positionMm + kAxisProbeMm * st.axis) - st.pixel;
  if (d.norm() < 1e-6) return o;
  o.present = true;
  o.tipPx = st.pixel;
  o.shaftDirPx = d.normalized();
  o.pxPerMm = (cam.project(st.positionMm - kJawScaleProbeMm * st.axis) - st.pixel).norm() / kJawScaleProbeMm;
  o.jawSpread = vision::measureJawSpread(image, o.tipPx, o.shaftDirPx, st.breadthPx, jaw);
  return o;
}

// Renders the script's poses at `times` and observes both tools on each (stills tracking).
struct Observed {
  interaction::ToolObservation grasper, scissors;
  vision::ToolState grasperState, scissorsState;
  std::optional<interaction::ToolObservation> grasperImage, scissorsImage;
};
Result<std::vector<Observed>> renderAndObserve(const gfx::Context& ctx, sim::MotionScript script,
                                               const std::vector<double>& times,
                                               const GestureExperimentOptions& o) {
  const camera::CameraModel cam = experimentCamera(o);
  auto simulator = sim::Simulator::create(ctx, std::move(script), gestureTools(), cam);
  if (!simulator) return makeError("report gestures: " + simulator.message());
  sim::Simulator& s = **simulator;
  // One stills tracker per tool: each frame measured on its own. The live tracker keeps a
  // tool whose strip another tool's shaft comes near only when the measurement agrees
  // with its prediction (ToolTracker: Occluded); a still has no prediction, so a tracker
  // of both tools would refuse every pair gesture whose shafts meet near a strip.
  vision::TrackerConfig tc;
  tc.stills = true;
  std::vector<std::unique_ptr<vision::ToolTracker>> trackers;
  for (const vision::ToolSpec& t : gestureTools())
    trackers.push_back(
        std::make_unique<vision::ToolTracker>(s.camera(), std::vector<vision::ToolSpec>{t}, tc));
  std::vector<Observed> out;
  Progress progress("report gestures: frames", static_cast<std::int64_t>(times.size()));
  for (std::size_t i = 0; i < times.size(); ++i) {
    progress.update(static_cast<std::int64_t>(i));
    auto radiance = s.renderRadiance(times[i]);
    if (!radiance) return makeError("report gestures: " + radiance.message());
    const cv::Mat image = s.expose(*radiance, static_cast<int>(i));
    const auto track = [&](std::size_t tool) {
      vision::ToolState st =
          trackers[tool]->process(image, static_cast<std::int64_t>(i), times[i] * 1000.0).at(0);
      st.toolIndex = static_cast<int>(tool);
      return st;
    };
    Observed ob;
    ob.grasperState = track(0);
    ob.scissorsState = track(1);
    ob.grasper = observe(ob.grasperState, image, s.camera(), o.jaw);
    ob.scissors = observe(ob.scissorsState, image, s.camera(), o.jaw);
    ob.grasperImage = observeStripBlob(image, gestureTools()[0], s.camera(), o.jaw);
    ob.scissorsImage = observeStripBlob(image, gestureTools()[1], s.camera(), o.jaw);
    out.push_back(ob);
  }
  return out;
}

interaction::ToolSample sampleOf(const vision::ToolState& st, const interaction::ToolObservation& ob,
                                 const std::string& role) {
  interaction::ToolSample t;
  t.name = st.tool;
  t.role = role;
  t.trusted = ob.present;
  t.tipPx = ob.tipPx;
  t.tipMm = st.positionMm;
  t.shaftDirPx = ob.shaftDirPx;
  t.shaftPxPerMm = ob.pxPerMm;
  return t;
}

std::string describeMiss(const ObservedGesture& s, ToolGesture got) {
  const auto tool = [](const interaction::ToolObservation& o, double jawDeg, std::uint32_t flags) {
    char b[96];
    if (!o.present) {
      const std::string why = vision::flagNames(flags & ~vision::flagBit(vision::TrackFlag::Predicted));
      return "absent (" + (why.empty() ? std::string("no measurement") : why) + ")";
    }
    std::snprintf(b, sizeof b, "%sjaw %.0f deg spread %s", o.imageOnly ? "image-only " : "", jawDeg,
                  o.jawSpread ? std::to_string(*o.jawSpread).substr(0, 5).c_str() : "-");
    return std::string(b);
  };
  const interaction::ShaftPair p = interaction::shaftPair(s.grasper, s.scissors);
  char b[320];
  std::snprintf(b, sizeof b, "%s -> %s: grasper %s; scissors %s; crossing %.1f / %.1f mm, %.0f deg",
                std::string(interaction::toolGestureName(s.truth)).c_str(),
                std::string(interaction::toolGestureName(got)).c_str(),
                tool(s.grasper, s.grasperJawDeg, s.grasperFlags).c_str(),
                tool(s.scissors, s.scissorsJawDeg, s.scissorsFlags).c_str(), p.alongGrasper, p.alongScissors,
                p.angleDeg);
  return b;
}

}  // namespace

GestureExperimentOptions GestureExperimentOptions::quick() {
  GestureExperimentOptions o;
  o.trainPerGesture = 8;
  o.testPerGesture = 8;
  o.ordinaryMinutes = 1;
  return o;
}

double GestureReport::recognitionPct(ToolGesture g) const {
  const auto& row = confusion[static_cast<std::size_t>(g)];
  int n = 0;
  for (int c : row) n += c;
  return n ? 100.0 * row[static_cast<std::size_t>(g)] / n : 0.0;
}

interaction::ToolObservation classifierView(const interaction::ToolObservation& tracked,
                                            const std::optional<interaction::ToolObservation>& image,
                                            double alongScale) {
  if (tracked.present || !image) return tracked;
  interaction::ToolObservation o = *image;
  o.pxPerMm *= alongScale;
  return o;
}

double fitAlongScale(const std::vector<ObservedGesture>& samples, double fallback) {
  std::vector<double> ratios;
  for (const ObservedGesture& s : samples)
    for (const auto& [tracked, image] :
         {std::pair{s.grasper, s.grasperImage}, std::pair{s.scissors, s.scissorsImage}})
      if (tracked.present && image && image->pxPerMm > 0) ratios.push_back(tracked.pxPerMm / image->pxPerMm);
  if (ratios.empty()) return fallback;
  std::nth_element(ratios.begin(), ratios.begin() + static_cast<std::ptrdiff_t>(ratios.size() / 2),
                   ratios.end());
  return ratios[ratios.size() / 2];
}

Result<std::vector<ObservedGesture>> observeGestures(const gfx::Context& ctx,
                                                     const std::vector<GesturePose>& poses,
                                                     const GestureExperimentOptions& options,
                                                     std::uint32_t seed) {
  sim::MotionScript script =
      baseScript(options, seed, kGestureHoldS * static_cast<double>(std::max<std::size_t>(1, poses.size())));
  std::vector<double> times;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const double t0 = kGestureHoldS * static_cast<double>(i);
    for (std::size_t tool = 0; tool < 2; ++tool) {
      sim::Keyframe k = tool == 0 ? poses[i].grasper : poses[i].scissors;
      k.t = t0;
      script.tools[tool].keyframes.push_back(k);
      k.t = t0 + 0.9 * kGestureHoldS;
      script.tools[tool].keyframes.push_back(k);
    }
    times.push_back(t0 + kGestureSampleS);
  }
  auto observed = renderAndObserve(ctx, std::move(script), times, options);
  if (!observed) return makeError(observed.message());
  std::vector<ObservedGesture> out;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    ObservedGesture g;
    g.truth = poses[i].truth;
    g.grasper = (*observed)[i].grasper;
    g.scissors = (*observed)[i].scissors;
    g.grasperJawDeg = poses[i].grasper.jawDeg;
    g.scissorsJawDeg = poses[i].scissors.jawDeg;
    g.grasperImage = (*observed)[i].grasperImage;
    g.scissorsImage = (*observed)[i].scissorsImage;
    g.grasperFlags = (*observed)[i].grasperState.flags;
    g.scissorsFlags = (*observed)[i].scissorsState.flags;
    out.push_back(g);
  }
  return out;
}

Result<GestureReport> runGestureExperiment(const gfx::Context& ctx, const GestureExperimentOptions& options) {
  if (options.trainSeed == options.testSeed)
    return makeError("report gestures: the training and held-out seeds must differ");
  GestureReport report;
  report.options = options;
  const camera::CameraModel cam = experimentCamera(options);
  const GesturePoseRanges ranges;
  const auto drawSet = [&](std::uint32_t seed, int perGesture) {
    std::mt19937 rng(seed);
    std::vector<GesturePose> poses;
    for (ToolGesture g : interaction::allToolGestures()) {
      const auto some = generateGesturePoses(g, perGesture, cam, ranges, rng);
      poses.insert(poses.end(), some.begin(), some.end());
    }
    return poses;
  };
  // Training: the along-shaft scale of image-only tools; the jaw spreads of lone tools, split
  // by their true opening; the mean crossing positions of triangles and double triangles.
  auto train =
      observeGestures(ctx, drawSet(options.trainSeed, options.trainPerGesture), options, options.trainSeed);
  if (!train) return makeError(train.message());
  report.alongScale = fitAlongScale(*train, 1.0);
  std::vector<double> closed, open, triangles, doubleTriangles;
  for (const ObservedGesture& s : *train) {
    const interaction::ToolObservation g = classifierView(s.grasper, s.grasperImage, report.alongScale),
                                       sc = classifierView(s.scissors, s.scissorsImage, report.alongScale);
    if (s.truth == ToolGesture::Triangle || s.truth == ToolGesture::DoubleTriangle) {
      const interaction::ShaftPair pair = interaction::shaftPair(g, sc);
      if (g.present && sc.present && pair.crossing)
        (s.truth == ToolGesture::Triangle ? triangles : doubleTriangles)
            .push_back(interaction::meanAlongMm(pair));
    }
    if (g.present == sc.present) continue;  // the spread names only a lone tool's gesture
    const auto& [ob, jaw] = g.present ? std::pair{g, s.grasperJawDeg} : std::pair{sc, s.scissorsJawDeg};
    if (ob.jawSpread) (jaw >= ranges.openJawMinDeg ? open : closed).push_back(*ob.jawSpread);
  }
  interaction::ToolGestureParams params = options.classifier;
  params.openJawSpread = interaction::fitThreshold(closed, open, params.openJawSpread);
  params.doubleTriangleAheadMm =
      interaction::fitThreshold(triangles, doubleTriangles, params.doubleTriangleAheadMm);
  report.jawThreshold = params.openJawSpread;
  report.triangleSplitMm = params.doubleTriangleAheadMm;
  auto test =
      observeGestures(ctx, drawSet(options.testSeed, options.testPerGesture), options, options.testSeed);
  if (!test) return makeError(test.message());
  for (ObservedGesture s : *test) {
    report.imageOnlyTools +=
        (!s.grasper.present && s.grasperImage) + (!s.scissors.present && s.scissorsImage);
    s.grasper = classifierView(s.grasper, s.grasperImage, report.alongScale);
    s.scissors = classifierView(s.scissors, s.scissorsImage, report.alongScale);
    const ToolGesture got = interaction::classifyToolGesture(s.grasper, s.scissors, params);
    ++report.confusion[static_cast<std::size_t>(s.truth)][static_cast<std::size_t>(got)];
    if (got != s.truth) report.misses.push_back(describeMiss(s, got));
  }
  // Ordinary two-handed motion.
  const double durationS = 60.0 * options.ordinaryMinutes;
  const int frames = std::max(1, static_cast<int>(std::lround(durationS * options.ordinarySampleHz)));
  const OrdinaryMotion motion = OrdinaryMotion::draw(options.testSeed + 1);
  sim::MotionScript script = baseScript(options, options.testSeed + 1, durationS);
  std::vector<double> times;
  for (int i = 0; i < frames; ++i) {
    const double t = i / options.ordinarySampleHz;
    script.tools[0].keyframes.push_back(motion.grasperAt(t));
    script.tools[1].keyframes.push_back(motion.scissorsAt(t));
    times.push_back(t);
  }
  auto observed = renderAndObserve(ctx, std::move(script), times, options);
  if (!observed) return makeError(observed.message());
  interaction::MenuConfig menu = interaction::MenuConfig::defaults();
  menu.gesture.recognition = params;
  const interaction::FovCircle fov{Eigen::Vector2d(cam.fov->cx, cam.fov->cy), cam.fov->radius};
  struct NoScans final : interaction::ScanNavigator {
    [[nodiscard]] std::size_t count(const std::string&) const override { return 0; }
    Result<std::string> open(const std::string&, std::size_t) override { return std::string(); }
    void close() override {}
  } noScans;
  auto mode = std::make_unique<interaction::GestureMode>(menu, fov, noScans);
  for (std::size_t i = 0; i < observed->size(); ++i) {
    Observed ob = (*observed)[i];
    ob.grasper = classifierView(ob.grasper, ob.grasperImage, report.alongScale);
    ob.scissors = classifierView(ob.scissors, ob.scissorsImage, report.alongScale);
    if (interaction::classifyToolGesture(ob.grasper, ob.scissors, params) == ToolGesture::Cross)
      ++report.ordinaryCrossFrames;
    interaction::FrameInput in;
    in.tS = times[i];
    in.frameIndex = static_cast<std::int64_t>(i);
    in.tools = {sampleOf(ob.grasperState, ob.grasper, "grasper"),
                sampleOf(ob.scissorsState, ob.scissors, "scissors")};
    if (interaction::crossPoint(in.tools[0], in.tools[1], fov, menu.gesture)) ++report.legacyCrossFrames;
    for (const interaction::Event& e : mode->update(in))
      if (e.type == "gesture") {
        ++report.ordinaryCrossActivations;
        mode = std::make_unique<interaction::GestureMode>(menu, fov, noScans);
      }
  }
  report.ordinaryFrames = frames;
  report.ordinaryS = durationS;
  return report;
}

std::string formatGestureReport(const GestureReport& r) {
  std::ostringstream os;
  char line[256];
  const auto& all = interaction::allToolGestures();
  os << "Tool-gesture recognition (thesis §4.1.2, table 4.1), held-out simulator renders\n";
  std::snprintf(
      line, sizeof line,
      "%dx%d, noise sigma %.1f; training seed %u (%d per gesture), held-out seed %u (%d per gesture)\n",
      r.options.width, r.options.height, r.options.noiseSigma, r.options.trainSeed, r.options.trainPerGesture,
      r.options.testSeed, r.options.testPerGesture);
  os << line;
  std::snprintf(line, sizeof line,
                "fitted on training: jaw spread threshold %.3f breadths, image-only along-shaft scale %.3f,\n"
                "  triangle / double triangle split at a mean crossing %.1f mm\n"
                "held-out tools seen from their strip blob alone (tracker refused them): %d\n\n",
                r.jawThreshold, r.alongScale, r.triangleSplitMm, r.imageOnlyTools);
  os << line << "Confusion matrix (rows: true gesture, columns: recognised)\n";
  std::snprintf(line, sizeof line, "%-16s", "");
  os << line;
  for (std::size_t c = 0; c < all.size(); ++c) {
    std::snprintf(line, sizeof line, " %5s", ("g" + std::to_string(c)).c_str());
    os << line;
  }
  os << '\n';
  for (std::size_t t = 0; t < all.size(); ++t) {
    std::snprintf(line, sizeof line, "g%zu %-13s", t,
                  std::string(interaction::toolGestureName(all[t])).c_str());
    os << line;
    for (std::size_t c = 0; c < all.size(); ++c) {
      std::snprintf(line, sizeof line, " %5d", r.confusion[t][c]);
      os << line;
    }
    os << '\n';
  }
  os << "\nRecognition (%)     measured  thesis  target\n";
  for (std::size_t t = 0; t < all.size(); ++t) {
    const std::string thesis = t == 0 ? "-" : std::to_string(static_cast<int>(kThesisRecognitionPct[t - 1]));
    std::snprintf(line, sizeof line, "%-18s %8.1f  %6s  %s\n",
                  std::string(interaction::toolGestureName(all[t])).c_str(), r.recognitionPct(all[t]),
                  thesis.c_str(),
                  r.recognitionPct(all[t]) >= kTargetRecognitionPct ? ">= 95 reached" : ">= 95 NOT reached");
    os << line;
  }
  std::snprintf(line, sizeof line,
                "\nOrdinary two-handed motion: %.1f min, %d frames classified (%.1f Hz)\n"
                "  frames recognised as cross: %d; shaft-geometry test alone (crossPoint): %d\n"
                "  cross activations (1.0 s hold, GestureMode): %d (target 0)\n",
                r.ordinaryS / 60.0, r.ordinaryFrames, r.options.ordinarySampleHz, r.ordinaryCrossFrames,
                r.legacyCrossFrames, r.ordinaryCrossActivations);
  os << line;
  if (!r.misses.empty()) os << "\nHeld-out samples recognised wrongly:\n";
  for (const std::string& m : r.misses) os << "  " << m << '\n';
  return os.str();
}

}  // namespace ts::report
