#pragma once
// The viewer's configuration (docs/VIEWER.md): toolsight.toml, then the
// command line on top of it. Relative paths in the file are taken relative to
// the file's folder. Every key is checked: an unknown key, a wrong type or an
// out-of-range value is one error naming the file and the key.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "app/interaction/contour_refiner.hpp"
#include "app/interaction/menu_config.hpp"
#include "core/result.hpp"

namespace ts::viewer {

struct OverlayToggles {
  bool markers = true;  // tracked tool tips, shaft labels
  bool status = true;   // the status line
  bool volume = true;   // the volume in the cube's box (when a volume is given)
  bool help = false;    // the key help
};

// A key press scripted at a stream time, as if typed in the surgeon window
// (lock-step sessions and the demo): "C" contour mode, "B" cube mode, "G" the
// next menu system, "R" reset, "M"/"V" overlay toggles, "P" screenshot, "A"
// attach the closed contour to the cube / detach it.
struct ScriptedKey {
  double tS = 0;
  std::string key;
};

struct CubeStart {
  double centreMm[3] = {0, 0, 100};  // thesis §3.5.1
  double sideMm = 100;
};

struct ViewerConfig {
  std::string
      source;  // SOURCE: cam:N, /dev/videoN, a video file, an image directory, gst:..., sim:SCRIPT.toml
  std::string calibration;  // camera YAML; optional with sim: (the simulator's own camera)
  std::string tools;        // tools.toml
  // auto (sim: its scripted presses, else the keyboard), serial:/dev/ttyUSB0[,BAUD], keyboard[:K1,K2], none
  std::string switchSource = "auto";
  std::string pointerTool;  // the tool that points (menus, grabs); empty: the tool whose role is grasper
  interaction::MenuConfig menu = interaction::MenuConfig::defaults();  // the [menu] table (docs/MENUS.md)
  std::string scans;   // scans folder (catalogue) for the scan view; empty: none
  std::string volume;  // volume drawn in the cube's box: phantom:ct, phantom:mr or a series folder
  OverlayToggles overlays;
  std::string mode = "cube";  // the tool mode at the start: "cube" or "contour"
  CubeStart cube;
  // [contour]: refine = "snake" | "none" (how a closed contour is refined on its frame), the snake's weights
  interaction::ContourRefineParams contour;
  std::vector<ScriptedKey> keys;  // [[run.key]]: scripted key presses, in time order
  // Running
  std::string out;          // headless output folder
  std::string events;       // JSON-lines event log
  std::int64_t frames = 0;  // stop after this many frames (0: the source's length)
  bool headless = false;
  bool lockstep = false;                  // capture, track and render every frame in order
  bool video = true;                      // headless: write OUT/surgeon.mp4 and OUT/scans.mp4 (and last PNGs)
  bool realtime = false;                  // headless too: play a file or sim: at its own rate on the threads
  bool loop = false;                      // files: start again at the end
  bool predict = false;                   // draw overlays extrapolated to the newest frame (Kalman velocity)
  double fps = 30;                        // image directories: frame rate; cameras: requested rate
  int width = 0, height = 0;              // cameras: requested size
  int scanWidth = 640, scanHeight = 480;  // the scan view's size
  std::string record;                     // --record DIR (session_recorder.hpp); a flag only, not a key
  // --keyframes N,N,...: frame numbers (from 0, increasing) whose surgeon and scan views are also written
  // as OUT/surgeon_NNNNNN.png and OUT/scans_NNNNNN.png (video_output.hpp); a flag only, not a key
  std::vector<std::int64_t> keyframes;
  std::string menuToml;  // the [menu] table as read (TOML), printed back whole by toToml
};

// "dwell" | "switch" | "gesture", or an error naming `what` (a flag or a key).
Result<interaction::MenuMode> parseMenuMode(const std::string& text, const std::string& what);

// The keys a scripted or typed press may name.
bool isViewerKey(const std::string& key);

// Reads toolsight.toml into `config` (keys absent from the file keep their value).
Status loadViewerConfig(const std::filesystem::path& path, ViewerConfig& config);
Status parseViewerConfig(std::string_view text, const std::string& sourceName,
                         const std::filesystem::path& baseDir, ViewerConfig& config);
// The effective configuration as TOML, in the file's own layout (--print-config).
std::string toToml(const ViewerConfig& config);
// Checks what the command line and the file cannot check alone (a source given, headless needs out, ...).
Status validate(const ViewerConfig& config);

}  // namespace ts::viewer
