#include "app/viewer/viewer_session.hpp"

#include <GLFW/glfw3.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <ctime>
#include <deque>
#include <future>
#include <glm/gtc/matrix_transform.hpp>
#include <mutex>
#include <thread>

#include "app/camera/camera_file.hpp"
#include "app/camera/engine_intrinsics.hpp"
#include "app/frames/frame_pool.hpp"
#include "app/input/key_switch.hpp"
#include "app/input/switch_spec.hpp"
#include "app/render/volume_source.hpp"
#include "app/scanview/scan_view.hpp"
#include "app/tracked/tracked_input.hpp"
#include "app/viewer/event_log.hpp"
#include "app/viewer/interaction_layer.hpp"
#include "app/viewer/scan_library.hpp"
#include "app/viewer/session_recorder.hpp"
#include "app/viewer/surgeon_overlay.hpp"
#include "app/viewer/video_output.hpp"
#include "app/viewer/viewer_source.hpp"
#include "app/viewer/volume_in_cube.hpp"
#include "app/vision/tool_tracker.hpp"
#include "app/vision/tracking_thread.hpp"
#include "core/log.hpp"
#include "core/process_memory.hpp"
#include "core/progress.hpp"
#include "engine/image_io.hpp"
#include "engine/offscreen_target.hpp"
#include "engine/renderer.hpp"
#include "engine/window_target.hpp"
#include "scans/catalogue.hpp"

namespace ts::viewer {

// Members of ViewerSession::Impl: not file-local, since a class with external
// linkage may not hold a type from an anonymous namespace (-Wsubobject-linkage).
struct KeyQueue {
  std::deque<std::pair<int, bool>> keys;  // (GLFW key, pressed)
};

// A volume read, converted to texels and summarised on a worker: what the UI thread uploads.
struct LoadedVolume {
  gfx::PreparedVolume volume;
  glm::dvec3 extentMm{0.0};  // physical size along the volume's axes
};

namespace {

namespace fs = std::filesystem;
using interaction::Event;

// Timings and rates of the pipeline (docs/VIEWER.md).
struct PipelineTiming {
  double noSignalAfterMs = 500;   // no new frame for this long: "NO VIDEO SIGNAL"
  double toolEventPeriodS = 0.1;  // `tool` events are decimated to 10 Hz
  int takeTimeoutMs = 20;         // the display waits this long for a tracked frame before polling input
  double reopenFirstMs = 500;     // a live source that fails is reopened after this, doubling up to
  double reopenMaxMs = 8000;
  double heapReleasePeriodMs = 10000;  // freed heap pages go back to the system this often (soak)
};
constexpr PipelineTiming kTiming;

const std::vector<std::string> kKeyHelp = {"Esc  quit",
                                           "?  this help",
                                           "Space  switch button 1",
                                           "Backspace  switch button 2",
                                           "C  contour mode",
                                           "B  cube mode",
                                           "G  gesture menu on/off",
                                           "R  reset cube and contour",
                                           "A  attach contour to cube / detach",
                                           "M  tool markers on/off",
                                           "V  volume on/off",
                                           "P  screenshot (PNG)"};

// The switch's name for a key (input::KeyBindings: "Space", "Backspace", "Enter", "F1".."F12", "A".."Z").
std::string switchKeyName(int key) {
  if (key == GLFW_KEY_SPACE) return "Space";
  if (key == GLFW_KEY_BACKSPACE) return "Backspace";
  if (key == GLFW_KEY_ENTER) return "Enter";
  if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F12) return "F" + std::to_string(key - GLFW_KEY_F1 + 1);
  if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z)
    return std::string(1, static_cast<char>('A' + (key - GLFW_KEY_A)));
  return "";
}

// The scripted or typed key for a GLFW key code ("" for keys the viewer does not map).
std::string keyName(int key) {
  switch (key) {
    case GLFW_KEY_C:
      return "C";
    case GLFW_KEY_B:
      return "B";
    case GLFW_KEY_G:
      return "G";
    case GLFW_KEY_R:
      return "R";
    case GLFW_KEY_M:
      return "M";
    case GLFW_KEY_V:
      return "V";
    case GLFW_KEY_P:
      return "P";
    case GLFW_KEY_A:
      return "A";
    default:
      return "";
  }
}

double round3(double v) { return std::round(v * 1000.0) / 1000.0; }

std::string wallClockNow() {
  const std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return buf;
}

// SIGINT / SIGTERM (Ctrl-C, a supervisor stopping the viewer) end the session
// as Esc does: threads joined, the session log and the videos finished.
std::atomic<bool> g_interrupted{false};
extern "C" void onInterrupt(int /*signal*/) { g_interrupted = true; }

// Installs the handlers for the session's lifetime and restores the previous ones.
class InterruptScope {
 public:
  InterruptScope() {
    g_interrupted = false;
    previousInt_ = std::signal(SIGINT, onInterrupt);
    previousTerm_ = std::signal(SIGTERM, onInterrupt);
  }
  ~InterruptScope() {
    std::signal(SIGINT, previousInt_);
    std::signal(SIGTERM, previousTerm_);
  }
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  void (*previousInt_)(int) = SIG_DFL;
  void (*previousTerm_)(int) = SIG_DFL;
};

void onKey(GLFWwindow* window, int key, int /*scancode*/, int action, int /*mods*/) {
  auto* q = static_cast<KeyQueue*>(glfwGetWindowUserPointer(window));
  if (q && action != GLFW_REPEAT) q->keys.emplace_back(key, action == GLFW_PRESS);
}

Result<LoadedVolume> loadVolume(const std::string& source) {
  auto series = render::loadVolumeSource(source);
  if (!series) return series.error();
  auto prepared = gfx::prepareVolume(render::toVolumeData(*series));
  if (!prepared) return prepared.error();
  return LoadedVolume{std::move(prepared).value(), render::physicalExtent(*series)};
}

}  // namespace

struct ViewerSession::Impl {
  ViewerConfig config;
  std::unique_ptr<gfx::Context> ctx;
  ViewerSource source;
  camera::CameraModel camera;
  gfx::Intrinsics engineCamera;
  std::vector<vision::ToolSpec> tools;
  std::string pointerTool;
  bool windowed = false;
  bool lockstep = false;

  // Surgeon view and scan view: a target and a renderer each.
  std::unique_ptr<gfx::RenderTarget> surgeonTarget, scanTarget;
  gfx::WindowTarget* surgeonWindow = nullptr;
  gfx::WindowTarget* scanWindow = nullptr;
  std::unique_ptr<gfx::Renderer> surgeon, scanRenderer;
  gfx::FrameContent content, scanContent;
  scanview::ScanView scanView;
  cv::Mat scanCanvas, scanImage;
  bool scanDirty = true;
  std::unique_ptr<VideoOutput> surgeonOut, scansOut;
  KeyQueue keys;

  // Volume and catalogue: read on workers, used when ready. The worker also converts the volume
  // to texels and builds its block grid; the UI thread only starts its upload (docs/VIEWER.md).
  std::future<Result<LoadedVolume>> volumeLoad;
  std::optional<gfx::TransferHandle> volumeTransfer;  // the overlay's table, uploaded at set-up
  std::optional<gfx::VolumeDraw> volume;
  std::future<Result<scans::Catalogue>> catalogueLoad;
  ScanLibrary library{scanView, [this] { scanDirty = true; }};
  std::unique_ptr<InteractionLayer> layer;
  interaction::VirtualCube startCube;
  std::size_t nextScriptedKey = 0;

  EventLog events;
  std::unique_ptr<SessionRecorder> recorder;  // --record
  StageStats stats;
  SessionSummary summary;

  // Display state.
  double firstTimeMs = -1;
  double lastTS = 0;
  double nextToolEventT = 0;
  std::vector<int> toolVisible;  // -1 unknown, 0 lost, 1 visible
  // The handle switch: the source's own script (sim:), or a serial radio / the keyboard / none.
  bool scriptedSwitch = false;
  std::unique_ptr<input::SwitchSource> switchSource;
  input::KeySwitch* keySwitch = nullptr;  // when switchSource is the keyboard (or a pedal)
  interaction::SwitchState lastSwitch;
  bool firstSwitch = true;
  std::deque<double> recentStamps;  // stream times of the last frames (fps)
  vision::TrackedFrame lastFrame;
  bool quit = false;
  bool screenshot = false;
  double lastLatencyMs = -1;

  // Messages from the capture thread, logged by the display thread.
  std::mutex pendingMutex;
  std::vector<std::pair<std::string, std::string>> pending;  // (type, message)

  Status setUp();
  Status openOutputs();
  Result<SessionSummary> run();
  Status runLockstep();
  Status runThreaded();
  Status show(const vision::TrackedFrame& frame, bool stale);
  Status drawScanView();
  void logFrameEvents(double tS, const std::vector<vision::ToolState>& states,
                      const interaction::SwitchState& sw);
  void handleKeys(double tS);
  void applyKey(const std::string& key, double tS);
  void writeEvents(const interaction::EventList& list) {
    for (const Event& e : list) events.write(e);
  }
  interaction::FrameInput frameInput(const vision::TrackedFrame& frame, double tS,
                                     const interaction::SwitchState& sw) const;
  void post(const std::string& type, const std::string& message) {
    std::lock_guard lock(pendingMutex);
    pending.emplace_back(type, message);
  }
  [[nodiscard]] std::int64_t expectedFrames() const;
  void drainPending(double tS) {
    std::vector<std::pair<std::string, std::string>> mine;
    {
      std::lock_guard lock(pendingMutex);
      mine.swap(pending);
    }
    for (const auto& [type, message] : mine) {
      Event e{tS, type, {}};
      e.fields["message"] = message;
      events.write(e);
      log::warn(message);
    }
  }
  void pollWindow() {
    if (g_interrupted) quit = true;
    if (!windowed) return;
    glfwPollEvents();
    if ((surgeonWindow && surgeonWindow->shouldClose()) || (scanWindow && scanWindow->shouldClose()))
      quit = true;
  }
};

Status ViewerSession::Impl::setUp() {
  windowed = !config.headless;
  if (windowed) {
    if (auto st = gfx::initWindowing(); !st) {
      log::info("view: no display (" + st.message() + "), rendering off-screen");
      windowed = false;
      if (config.out.empty()) config.out = "out";
    }
  }
  auto src = openViewerSource(config.source, config);
  if (!src) return src.error();
  source = std::move(*src);
  // Headless, a file or the simulator is played in lock-step (deterministic); a live source never waits.
  lockstep = config.lockstep || (!windowed && !source.frames->live() && !config.realtime);
  library.setBackground(!lockstep);  // live: DICOM series are read on a worker
  if (!config.calibration.empty()) {
    auto cam = camera::loadCameraModel(config.calibration);
    if (!cam) return cam.error();
    camera = *cam;
  } else if (source.camera) {
    camera = *source.camera;
  } else {
    return makeError("--calibration: required for " + config.source + " (it has no camera of its own)");
  }
  engineCamera = camera::toEngineIntrinsics(camera);
  auto specs = vision::loadToolSpecs(config.tools);
  if (!specs) return specs.error();
  tools = *specs;
  pointerTool = config.pointerTool;
  if (pointerTool.empty())
    for (const auto& t : tools)
      if (t.role == vision::ToolRole::Grasper) {
        pointerTool = t.name;
        break;
      }
  if (pointerTool.empty() && !tools.empty()) pointerTool = tools.front().name;
  toolVisible.assign(tools.size(), -1);
  scriptedSwitch = config.switchSource == "auto" && source.switchAt;
  if (!scriptedSwitch) {
    auto spec = input::parseSwitchSource(config.switchSource == "auto" ? "keyboard" : config.switchSource);
    if (!spec) return makeError("--switch: " + spec.message());
    auto sw = input::openSwitchSource(*spec);
    if (!sw) return sw.error();
    switchSource = std::move(*sw);
    keySwitch = dynamic_cast<input::KeySwitch*>(switchSource.get());
  }

  gfx::ContextOptions o;
  o.presentation = windowed;
  auto c = gfx::Context::create(o);
  if (!c) return c.error();
  ctx = std::move(*c);

  const int w = camera.width, h = camera.height;
  if (windowed) {
    auto sw = gfx::WindowTarget::create(*ctx, w, h, "ToolSight — surgeon view");
    if (!sw) return sw.error();
    surgeonWindow = sw->get();
    surgeonTarget = std::move(*sw);
    glfwSetWindowUserPointer(surgeonWindow->window(), &keys);
    glfwSetKeyCallback(surgeonWindow->window(), onKey);
    auto scw = gfx::WindowTarget::create(*ctx, config.scanWidth, config.scanHeight, "ToolSight — scans");
    if (!scw) return scw.error();
    scanWindow = scw->get();
    scanTarget = std::move(*scw);
    glfwSetWindowUserPointer(scanWindow->window(), &keys);
    glfwSetKeyCallback(scanWindow->window(), onKey);
    if (gfx::monitorCount() > 1) scanWindow->moveToMonitor(1);
  } else {
    auto st = gfx::OffscreenTarget::create(
        *ctx, vk::Extent2D{static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h)});
    if (!st) return st.error();
    surgeonTarget = std::move(*st);
    auto sc = gfx::OffscreenTarget::create(*ctx, vk::Extent2D{static_cast<std::uint32_t>(config.scanWidth),
                                                              static_cast<std::uint32_t>(config.scanHeight)});
    if (!sc) return sc.error();
    scanTarget = std::move(*sc);
  }
  auto r = gfx::Renderer::create(*ctx, *surgeonTarget, engineCamera);
  if (!r) return r.error();
  surgeon = std::move(*r);
  gfx::Intrinsics scanCam;
  scanCam.width = config.scanWidth;
  scanCam.height = config.scanHeight;
  scanCam.cx = (scanCam.width - 1) / 2.0;
  scanCam.cy = (scanCam.height - 1) / 2.0;
  auto sr = gfx::Renderer::create(*ctx, *scanTarget, scanCam);
  if (!sr) return sr.error();
  scanRenderer = std::move(*sr);

  const interaction::FovCircle fov =
      camera.fov ? interaction::FovCircle{{camera.fov->cx, camera.fov->cy}, camera.fov->radius}
                 : interaction::FovCircle::inscribed(camera.width, camera.height);
  startCube = interaction::VirtualCube(
      Eigen::Vector3d(config.cube.centreMm[0], config.cube.centreMm[1], config.cube.centreMm[2]),
      Eigen::Quaterniond::Identity(), config.cube.sideMm);
  interaction::ContourRefineParams refine = config.contour;
  for (const auto& t : tools)
    refine.instrumentDiameterMm = std::max(refine.instrumentDiameterMm, t.diameterMm);
  layer = std::make_unique<InteractionLayer>(config.menu, fov, library, pointerTool, engineCamera, startCube,
                                             refine);
  layer->setWaitForRefinement(lockstep);
  if (config.mode == "contour") {
    interaction::EventList ignored;
    layer->setMode(ToolMode::Contour, 0, ignored);
  }
  if (!config.scans.empty()) {
    const std::string dir = config.scans;
    catalogueLoad = std::async(std::launch::async, [dir] { return scans::scanFolder(dir); });
    if (lockstep) catalogueLoad.wait();
  }
  if (!config.volume.empty()) {
    const std::string v = config.volume;
    volumeLoad = std::async(std::launch::async, [v] { return loadVolume(v); });
    // The overlay shows bone: the CT bone preset's table over its own window.
    auto transfer = surgeon->addTransferFunction(
        render::toTransferFunction(scans::transferPreset(scans::TransferPreset::CtBone)));
    if (!transfer) return transfer.error();
    volumeTransfer = *transfer;
    if (auto st = surgeon->prepareVolumePipelines(gfx::VolumeMode::Direct, false); !st) return st;
    if (lockstep) volumeLoad.wait();  // lock-step runs are deterministic: the volume is there from frame 0
  }
  return openOutputs();
}

Status ViewerSession::Impl::openOutputs() {
  if (!config.record.empty()) {
    auto r = SessionRecorder::create(config.record, config, camera,
                                     source.loggedSource.empty() ? config.source : source.loggedSource,
                                     source.frames->fps());
    if (!r) return r.error();
    recorder = std::move(*r);
  }
  if (!config.events.empty() || recorder) {  // a recording always keeps the session log
    auto e = EventLog::open(config.events.empty() ? recorder->sessionLogPath() : fs::path(config.events));
    if (!e) return e.error();
    events = std::move(*e);
  }
  if (!windowed && config.video) {
    const double fps = source.frames->fps();
    surgeonOut = std::make_unique<VideoOutput>(config.out, "surgeon", fps, true, config.keyframes);
    scansOut = std::make_unique<VideoOutput>(config.out, "scans", fps, true, config.keyframes);
  }
  return {};
}

void ViewerSession::Impl::logFrameEvents(double tS, const std::vector<vision::ToolState>& states,
                                         const interaction::SwitchState& sw) {
  if (firstSwitch || sw.button1 != lastSwitch.button1 || sw.button2 != lastSwitch.button2 ||
      sw.linkOk != lastSwitch.linkOk) {
    if (!firstSwitch && sw.linkOk != lastSwitch.linkOk) {
      Event w{tS, "warning", {}};
      w.fields["message"] = sw.linkOk ? "switch link restored" : "SWITCH LINK LOST";
      events.write(w);
    }
    Event e{tS, "switch", {}};
    e.fields["button1"] = sw.button1;
    e.fields["button2"] = sw.button2;
    e.fields["link"] = sw.linkOk;
    events.write(e);
    lastSwitch = sw;
    firstSwitch = false;
  }
  const bool periodic = tS + 1e-9 >= nextToolEventT;
  if (periodic)
    nextToolEventT = (std::floor(tS / kTiming.toolEventPeriodS + 1e-9) + 1) * kTiming.toolEventPeriodS;
  for (std::size_t i = 0; i < states.size() && i < toolVisible.size(); ++i) {
    const vision::ToolState& s = states[i];
    const int vis = s.trusted() ? 1 : 0;
    const bool changed = vis != toolVisible[i];
    if (changed && toolVisible[i] != -1) {
      Event w{tS, "warning", {}};
      w.fields["message"] = s.tool + (vis ? " found" : " lost");
      events.write(w);
    }
    toolVisible[i] = vis;
    if (!periodic && !changed) continue;
    Event e{tS, "tool", {}};
    e.fields["tool"] = s.tool;
    e.fields["visible"] = vis == 1;
    if (vis) {
      e.fields["u"] = round3(s.pixel.x());
      e.fields["v"] = round3(s.pixel.y());
      e.fields["x_mm"] = round3(s.positionMm.x());
      e.fields["y_mm"] = round3(s.positionMm.y());
      e.fields["z_mm"] = round3(s.positionMm.z());
    }
    events.write(e);
  }
}

void ViewerSession::Impl::handleKeys(double tS) {
  while (!keys.keys.empty()) {
    const auto [key, pressed] = keys.keys.front();
    keys.keys.pop_front();
    if (keySwitch) keySwitch->keyEvent(switchKeyName(key), pressed, frames::steadyNowMs());
    if (!pressed) continue;
    if (key == GLFW_KEY_ESCAPE)
      quit = true;
    else if (key == GLFW_KEY_SLASH)
      config.overlays.help = !config.overlays.help;  // '?' on US layouts
    else if (const std::string name = keyName(key); !name.empty())
      applyKey(name, tS);
  }
  while (nextScriptedKey < config.keys.size() && config.keys[nextScriptedKey].tS <= tS + 1e-9)
    applyKey(config.keys[nextScriptedKey++].key, tS);
}

void ViewerSession::Impl::applyKey(const std::string& key, double tS) {
  Event k{tS, "key", {}};
  k.fields["key"] = key;
  events.write(k);
  if (recorder) recorder->key(key, tS);
  interaction::EventList out;
  if (key == "C")
    layer->setMode(ToolMode::Contour, tS, out);
  else if (key == "B")
    layer->setMode(ToolMode::Cube, tS, out);
  else if (key == "G") {
    // Gesture mode and back to the configured ring (dwell when the configuration is gesture).
    const interaction::MenuMode ring =
        config.menu.mode == interaction::MenuMode::Gesture ? interaction::MenuMode::Dwell : config.menu.mode;
    const interaction::MenuMode next =
        layer->menuMode() == interaction::MenuMode::Gesture ? ring : interaction::MenuMode::Gesture;
    layer->setMenuMode(next);
    Event e{tS, "menu_mode", {}};
    e.fields["mode"] = std::string(interaction::menuModeName(next));
    out.push_back(e);
  } else if (key == "R")
    out = layer->reset(startCube, tS);
  else if (key == "M")
    config.overlays.markers = !config.overlays.markers;
  else if (key == "V")
    config.overlays.volume = !config.overlays.volume;
  else if (key == "P")
    screenshot = true;
  else if (key == "A")
    out = layer->toggleAttach(tS);
  writeEvents(out);
}

interaction::FrameInput ViewerSession::Impl::frameInput(const vision::TrackedFrame& frame, double tS,
                                                        const interaction::SwitchState& sw) const {
  return tracked::trackedFrameInput(frame.states, tools, camera, tS, frame.index, sw);
}

Status ViewerSession::Impl::drawScanView() {
  if (!scanDirty && !scanImage.empty()) {
    if (scansOut) return scansOut->write(scanImage);
    return {};
  }
  scanView.compose(config.scanWidth, config.scanHeight, scanCanvas, scanContent);
  if (scansOut) {
    auto img = scanRenderer->renderAndRead(scanContent);
    if (!img) return img.error();
    scanImage = *img;
    scanDirty = false;
    return scansOut->write(scanImage);
  }
  scanDirty = false;
  return scanRenderer->render(scanContent);
}

Status ViewerSession::Impl::show(const vision::TrackedFrame& frame, bool stale) {
  const double t0 = frames::steadyNowMs();
  if (firstTimeMs < 0) firstTimeMs = frame.timeMs;
  const double tS = (frame.timeMs - firstTimeMs) / 1000.0;
  drainPending(tS);
  if (!stale) {
    lastTS = tS;
    handleKeys(tS);
    interaction::SwitchState sw;
    if (scriptedSwitch) {
      sw = source.switchAt(frame.timeMs / 1000.0);
    } else if (switchSource) {
      (void)switchSource->poll(frames::steadyNowMs());
      sw = switchSource->state();
    }
    logFrameEvents(tS, frame.states, sw);
    if (recorder)
      if (auto st = recorder->frame(frame.bgr, frame.index, frame.timeMs, sw); !st) return st;
    writeEvents(layer->update(frameInput(frame, tS, sw), frame.bgr));
    recentStamps.push_back(frame.timeMs);
    while (recentStamps.size() > 30) recentStamps.pop_front();
  }
  if (catalogueLoad.valid() && catalogueLoad.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    auto cat = catalogueLoad.get();
    if (!cat) {
      post("warning", "scans unavailable: " + cat.message());
    } else {
      for (const scans::LoadError& e : cat->errors)
        post("warning", "scan unavailable: " + e.file.string() + ": " + e.reason);
      library.setCatalogue(std::move(*cat));
    }
    drainPending(tS);
  }
  for (const std::string& failure : library.poll()) post("warning", "scan unavailable: " + failure);
  if (volumeLoad.valid() && volumeLoad.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    auto v = volumeLoad.get();
    if (!v) {
      post("warning", "volume unavailable: " + v.message());
    } else {
      // Lock-step: copied at once, drawn from this frame on (deterministic). Live: streamed in
      // slabs by the next frames, drawn once it is up; no frame waits for it.
      auto handle =
          lockstep ? surgeon->addVolume(v->volume) : surgeon->beginVolumeUpload(std::move(v->volume));
      if (!handle) return handle.error();
      const glm::dvec3 ext = v->extentMm;
      // The cube carries the scan: it takes the scan's proportions, its largest side kept.
      const double scale = layer->cube().sideMm() / std::max({ext.x, ext.y, ext.z});
      writeEvents(layer->setCube(
          interaction::VirtualCube::boxOfExtent(layer->cube().centre(), layer->cube().rotation(),
                                                Eigen::Vector3d(ext.x, ext.y, ext.z) * scale),
          tS));
      gfx::VolumeDraw d;
      d.volume = *handle;
      d.mode = gfx::VolumeMode::Direct;
      d.transfer = volumeTransfer;
      d.window = render::toValueWindow(*scans::transferPreset(scans::TransferPreset::CtBone).window);
      d.opacity = 0.6f;
      volume = d;
    }
    drainPending(tS);
  }

  content.clear();
  content.video = &frame.bgr;
  content.overlay.setCamera(engineCamera);
  if (!stale && config.overlays.markers) drawToolMarkers(content.overlay, frame.states);
  if (volume && config.overlays.volume) {
    content.volumes.push_back(*volume);
    content.volumes.back().boxToCamera = volumeBoxToCamera(layer->cube());
  }
  if (!stale) layer->draw(content.overlay);
  if (config.overlays.status) {
    StatusLine s;
    if (recentStamps.size() > 1)
      s.streamFps = 1000.0 * static_cast<double>(recentStamps.size() - 1) /
                    (recentStamps.back() - recentStamps.front());
    s.latencyMs = lockstep ? -1 : lastLatencyMs;
    for (std::size_t i = 0; i < frame.states.size(); ++i)
      s.toolStates.push_back(frame.states[i].tool + (frame.states[i].trusted() ? " ok" : " lost"));
    s.button1 = lastSwitch.button1;
    s.button2 = lastSwitch.button2;
    s.switchLinkOk = lastSwitch.linkOk;
    if (!lastSwitch.linkOk) s.warnings.push_back("SWITCH LINK LOST");
    drawStatusLine(content.overlay, s, camera.width, camera.height);
  }
  if (stale) drawNoSignal(content.overlay, camera.width, camera.height);
  if (config.overlays.help) drawKeyHelp(content.overlay, kKeyHelp);
  const double t1 = frames::steadyNowMs();

  if (surgeonOut || screenshot) {
    auto img = surgeon->renderAndRead(content);
    if (!img) return img.error();
    if (surgeonOut)
      if (auto st = surgeonOut->write(*img); !st) return st;
    if (screenshot) {
      screenshot = false;
      const std::string name = "toolsight-" + wallClockNow() + ".png";
      if (gfx::writeImage(name, *img)) log::info("view: screenshot " + name);
    }
  } else {
    // Composite done = the frame's fence signalled, not its submission (lavapipe rasterises
    // on its own threads after the submit returns).
    bool rendered = false;
    if (auto st = surgeon->render(content, &rendered); !st) return st;
    if (rendered)
      if (auto st = surgeon->waitLastFrame(); !st) return st;
  }
  const double t2 = frames::steadyNowMs();
  if (!stale) {
    lastLatencyMs = t2 - frame.capturedAtMs;
    stats.latencyMs.add(lastLatencyMs);
    stats.composeMs.add(t1 - t0);
    stats.renderMs.add(t2 - t1);
    if (frame.trackedAtMs > 0) stats.trackMs.add(frame.trackedAtMs - frame.capturedAtMs);
    ++stats.framesShown;
    summary.streamSeconds = tS;
    if (stats.framesShown == 2) {
      surgeon->markWarm();
      scanRenderer->markWarm();
    }
  }
  return drawScanView();
}

std::int64_t ViewerSession::Impl::expectedFrames() const {
  return config.frames > 0 ? config.frames : source.frames->frameCount();
}

Status ViewerSession::Impl::runLockstep() {
  vision::ToolTracker tracker(camera, tools);
  Progress progress("view", expectedFrames());
  vision::TrackedFrame tf;
  frames::Frame f;
  for (;;) {
    pollWindow();
    if (quit || (config.frames > 0 && stats.framesShown >= config.frames)) break;
    auto more = source.frames->next(f);
    if (!more) {
      post("fault", more.message());
      break;
    }
    if (!*more) break;
    ++stats.framesCaptured;
    if (f.bgr.cols != camera.width || f.bgr.rows != camera.height)
      return makeError(config.source + ": frame " + std::to_string(f.index) + " is " +
                       std::to_string(f.bgr.cols) + "x" + std::to_string(f.bgr.rows) +
                       ", the calibration is " + std::to_string(camera.width) + "x" +
                       std::to_string(camera.height));
    tf.states = tracker.process(f.bgr, f.index, f.timeMs);
    tf.bgr = f.bgr;
    tf.index = f.index;
    tf.timeMs = f.timeMs;
    tf.capturedAtMs = f.capturedAtMs;
    tf.trackedAtMs = frames::steadyNowMs();
    if (auto st = show(tf, false); !st) return st;
    progress.update(stats.framesShown);
    lastFrame = tf;
  }
  return {};
}

Status ViewerSession::Impl::runThreaded() {
  // lavapipe compiles a pipeline on its first draw (the first frame took 0.2-0.7 s and the display
  // dropped the frames tracked meanwhile): one invisible frame per view before the stream starts.
  const std::array<float, 2> surgeonText{kSurgeonTextPx, InteractionLayer::kLabelPx};
  if (auto st = surgeon->warmUp(surgeonText); !st) return st;
  if (auto st = scanRenderer->warmUp(); !st) return st;
  // The scan view's first content too (its text, its canvas): drawn again, for real, on frame 0.
  scanView.compose(config.scanWidth, config.scanHeight, scanCanvas, scanContent);
  for (std::uint32_t k = 0; k < gfx::Renderer::kFramesInFlight; ++k)
    if (auto st = scanRenderer->render(scanContent); !st || !(st = scanRenderer->waitLastFrame())) return st;
  vision::TrackingThread tracking(std::make_unique<vision::ToolTracker>(camera, tools));
  std::atomic<bool> stop{false}, captureDone{false};
  std::atomic<std::int64_t> lastSubmitted{-1}, captured{0};
  const bool live = source.frames->live();
  std::mutex newestMutex;  // --predict: the newest captured frame, for the overlays to be carried to
  vision::TrackedFrame newest;
  std::thread capture([&] {
    frames::FramePool pool;  // no image allocation per frame once warmed up (sources that read in place)
    const auto start = std::chrono::steady_clock::now();
    double firstMs = -1;
    double reopenMs = kTiming.reopenFirstMs;
    double lastHeapReleaseMs = frames::steadyNowMs();
    while (!stop) {
      frames::Frame f;
      f.bgr = pool.take();  // a buffer the tracker and the display no longer hold, or none
      auto more = source.frames->next(f);
      if (!more || !*more) {
        if (!live) {
          if (!more) post("fault", more.message());
          break;
        }
        post("fault", config.source + ": " + (more ? std::string("the stream ended") : more.message()) +
                          "; reopening in " + std::to_string(static_cast<int>(reopenMs)) + " ms");
        std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<int>(reopenMs)));
        reopenMs = std::min(2 * reopenMs, kTiming.reopenMaxMs);
        auto again = openViewerSource(config.source, config);
        if (again) {
          source.frames = std::move(again->frames);
          post("warning", config.source + ": reopened");
          reopenMs = kTiming.reopenFirstMs;
        }
        continue;
      }
      if (!live) {  // play a file or the simulator at its own rate
        if (firstMs < 0) firstMs = f.timeMs;
        std::this_thread::sleep_until(
            start + std::chrono::microseconds(static_cast<std::int64_t>(1000.0 * (f.timeMs - firstMs))));
        f.capturedAtMs = frames::steadyNowMs();
      }
      if (f.bgr.cols != camera.width || f.bgr.rows != camera.height) {
        post("fault", config.source + ": frame " + std::to_string(f.index) + " has the wrong size, skipped");
        continue;
      }
      pool.keep(f.bgr);
      ++captured;
      if (config.predict) {
        std::lock_guard lock(newestMutex);
        newest.bgr = f.bgr;
        newest.index = f.index;
        newest.timeMs = f.timeMs;
        newest.capturedAtMs = f.capturedAtMs;
      }
      tracking.submit(f.bgr, f.index, f.timeMs, f.capturedAtMs);
      lastSubmitted = f.index;
      if (frames::steadyNowMs() - lastHeapReleaseMs > kTiming.heapReleasePeriodMs) {
        releaseFreeHeapPages();  // here, not on the display's thread: a few ms at most
        lastHeapReleaseMs = frames::steadyNowMs();
      }
      if (config.frames > 0 && captured >= config.frames) break;
    }
    captureDone = true;
  });

  std::int64_t lastIndex = -1;
  double lastArrival = frames::steadyNowMs();
  bool noSignal = false;
  Status result;
  vision::TrackedFrame tf, drawn;  // reused every frame (their state vectors keep their capacity)
  while (!quit) {
    pollWindow();
    if (tracking.takeNewer(lastIndex, kTiming.takeTimeoutMs, tf)) {
      if (noSignal) post("warning", "video signal back");
      noSignal = false;
      drawn.index = -1;
      if (config.predict) {  // draw on the newest frame, the states carried to it
        std::lock_guard lock(newestMutex);
        if (newest.index > tf.index) vision::extrapolateTo(tf, newest, camera, drawn);
      }
      if (auto st = show(drawn.index > tf.index ? drawn : tf, false); !st) {
        result = st;
        break;
      }
      lastIndex = tf.index;
      lastFrame = tf;
      lastArrival = frames::steadyNowMs();
      continue;
    }
    if (captureDone) {
      const std::int64_t last = lastSubmitted;
      if (last < 0 || lastIndex >= last || !tracking.waitFor(last, 1000)) {
        vision::TrackedFrame rest;
        if (tracking.takeNewer(lastIndex, 0, rest)) {
          if (auto st = show(rest, false); !st) result = st;
        }
        break;
      }
      continue;
    }
    if (frames::steadyNowMs() - lastArrival > kTiming.noSignalAfterMs && lastFrame.index >= 0) {
      if (!noSignal) post("warning", "NO VIDEO SIGNAL");
      noSignal = true;
      if (auto st = show(lastFrame, true); !st) {
        result = st;
        break;
      }
    }
  }
  stop = true;
  capture.join();
  tracking.stop();
  stats.framesCaptured = captured;
  stats.droppedAtTracker = tracking.droppedFrames();
  stats.droppedAtDisplay = tracking.droppedUntaken();
  return result;
}

Result<SessionSummary> ViewerSession::Impl::run() {
  configureHeap(HeapPolicy::longRun());  // hours: freed frames and volumes go back to the system (soak)
  stats.reserve(config.frames > 0 ? static_cast<std::size_t>(config.frames)
                                  : SampleReservoir::kDefaultCapacity);
  {
    Event e{0, "session_started", {}};
    e.fields["source"] = source.loggedSource.empty() ? config.source : source.loggedSource;
    e.fields["width"] = camera.width;
    e.fields["height"] = camera.height;
    e.fields["fps"] = round3(source.frames->fps());
    nlohmann::ordered_json names = nlohmann::ordered_json::array();
    for (const auto& t : tools) names.push_back(t.name);
    e.fields["tools"] = names;
    e.fields["pointer_tool"] = pointerTool;
    e.fields["menu"] = std::string(interaction::menuModeName(config.menu.mode));
    e.fields["lockstep"] = lockstep;
    e.fields["started_at"] = wallClockNow();  // wall clock: the one field a replay does not reproduce
    events.write(e);
  }
  Status st;
  {
    const InterruptScope interrupts;
    st = lockstep ? runLockstep() : runThreaded();
  }
  surgeon->waitIdle();
  scanRenderer->waitIdle();
  drainPending(lastTS);
  if (!st) {
    Event e{lastTS, "fault", {}};
    e.fields["message"] = st.message();
    events.write(e);
    summary.deviceLost = st.message().find("device lost") != std::string::npos ||
                         st.message().find("DeviceLost") != std::string::npos;
  }
  {
    Event e{lastTS, "session_ended", {}};
    e.fields["frames_captured"] = stats.framesCaptured;
    e.fields["frames_shown"] = stats.framesShown;
    e.fields["dropped_at_tracker"] = stats.droppedAtTracker;
    e.fields["dropped_at_display"] = stats.droppedAtDisplay;
    // GPU resources the two renderers created while rendering after warm-up: 0 when nothing grows per
    // frame (the uploads the session asked for, a volume or a scan, are counted apart).
    e.fields["late_gpu_allocations"] = surgeon->lateAllocations() + scanRenderer->lateAllocations();
    const Percentiles l = stats.latencyMs.percentiles();
    nlohmann::ordered_json timing;  // wall clock: differs between runs
    timing["latency_median_ms"] = round3(l.median);
    timing["latency_p99_ms"] = round3(l.p99);
    e.fields["timing"] = timing;
    events.write(e);
  }
  if (!st && !summary.deviceLost) return st.error();
  if (surgeonOut) {
    if (auto s = surgeonOut->finish(); !s) return s.error();
    summary.outputs.push_back(surgeonOut->describe());
  }
  if (scansOut) {
    if (auto s = scansOut->finish(); !s) return s.error();
    summary.outputs.push_back(scansOut->describe());
  }
  if (auto s = events.finish(); !s) return s.error();
  if (recorder) {
    if (auto s = recorder->finish(config.events); !s) return s.error();
    summary.outputs.push_back(recorder->dir().string() + " (recording)");
  }
  if (!config.events.empty()) summary.outputs.push_back(config.events);
  summary.frames = stats.framesShown;
  summary.validationMessages = ctx->validationMessages();
  summary.stats = stats;
  summary.eventsByType = events.countsByType();
  if (surgeon->lateAllocations() > 0)
    log::info("view: " + std::to_string(surgeon->lateAllocations()) +
              " GPU buffer growths after the first frames");
  if (const auto uploads = surgeon->uploadsAfterWarmUp() + scanRenderer->uploadsAfterWarmUp(); uploads > 0)
    log::info("view: " + std::to_string(uploads) + " GPU uploads after the first frames (volumes, scans)");
  return summary;
}

Result<std::unique_ptr<ViewerSession>> ViewerSession::create(const ViewerConfig& config) {
  if (auto st = validate(config); !st) return st.error();
  auto s = std::unique_ptr<ViewerSession>(new ViewerSession);
  s->impl_ = std::make_unique<Impl>();
  s->impl_->config = config;
  if (auto st = s->impl_->setUp(); !st) return st.error();
  return s;
}

ViewerSession::~ViewerSession() = default;

Result<SessionSummary> ViewerSession::run() { return impl_->run(); }

}  // namespace ts::viewer
