#include "app/viewer/viewer_config.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <map>
#include <sstream>

#include "app/toml_document.hpp"
#include "app/viewer/session_recorder.hpp"
#include "core/number_text.hpp"
#include "core/text_file.hpp"

namespace ts::viewer {
namespace {

namespace fs = std::filesystem;

// One table's keys: each known key has a reader; any other key is an error.
class TableReader {
 public:
  TableReader(const std::string& source, std::string prefix, const fs::path& baseDir)
      : source_(source), prefix_(std::move(prefix)), baseDir_(baseDir) {}

  void text(const std::string& key, std::string& field) {
    readers_[key] = [this, key, &field](const toml::node& n) -> Status {
      auto v = n.value<std::string>();
      if (!n.is_string() || !v) return err(key, "expected a string");
      field = *v;
      return {};
    };
  }
  // A path: relative to the config file's folder (a "sim:" or "phantom:" prefix is kept).
  void path(const std::string& key, std::string& field) {
    readers_[key] = [this, key, &field](const toml::node& n) -> Status {
      auto v = n.value<std::string>();
      if (!n.is_string() || !v) return err(key, "expected a string");
      field = resolve(*v);
      return {};
    };
  }
  void flag(const std::string& key, bool& field) {
    readers_[key] = [this, key, &field](const toml::node& n) -> Status {
      auto v = n.value<bool>();
      if (!n.is_boolean() || !v) return err(key, "expected true or false");
      field = *v;
      return {};
    };
  }
  void integer(const std::string& key, std::int64_t lo, std::int64_t hi,
               const std::function<void(std::int64_t)>& set) {
    readers_[key] = [this, key, lo, hi, set](const toml::node& n) -> Status {
      // Only an integer node is asked for its value: toml++ converts a float to an integer
      // without a range check (undefined past 64 bits).
      const auto v = n.is_integer() ? n.value<std::int64_t>() : std::nullopt;
      if (!v) return err(key, "expected an integer");
      if (*v < lo || *v > hi)
        return err(
            key, std::to_string(*v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      set(*v);
      return {};
    };
  }
  void number(const std::string& key, double lo, double hi, double& field) {
    readers_[key] = [this, key, lo, hi, &field](const toml::node& n) -> Status {
      auto v = n.value<double>();
      if (!n.is_number() || !v) return err(key, "expected a number");
      if (!std::isfinite(*v) || *v < lo || *v > hi) {
        std::ostringstream os;
        os << *v << " is outside [" << lo << ", " << hi << "]";
        return err(key, os.str());
      }
      field = *v;
      return {};
    };
  }
  void custom(const std::string& key, std::function<Status(const toml::node&)> read) {
    readers_[key] = std::move(read);
  }

  Status read(const toml::table& table) const {
    for (const auto& [k, node] : table) {
      const std::string key(k.str());
      auto it = readers_.find(key);
      if (it == readers_.end()) return err(key, "unknown key");
      if (auto st = it->second(node); !st) return st;
    }
    return {};
  }
  [[nodiscard]] Error err(const std::string& key, const std::string& why) const {
    return makeError(source_ + ": " + prefix_ + key + ": " + why);
  }

 private:
  [[nodiscard]] std::string resolve(const std::string& p) const {
    if (p.empty()) return p;
    for (const char* scheme : {"sim:", "phantom:", "cam:", "gst:", "serial:"}) {
      const std::string s(scheme);
      if (p.rfind(s, 0) == 0) {
        if (s != "sim:" && s != "serial:") return p;
        const fs::path rest(p.substr(s.size()));
        return s == "sim:" && rest.is_relative() ? s + (baseDir_ / rest).lexically_normal().string() : p;
      }
    }
    const fs::path q(p);
    return q.is_relative() ? (baseDir_ / q).lexically_normal().string() : p;
  }

  const std::string& source_;
  std::string prefix_;
  fs::path baseDir_;
  std::map<std::string, std::function<Status(const toml::node&)>> readers_;
};

}  // namespace

Result<interaction::MenuMode> parseMenuMode(const std::string& text, const std::string& what) {
  if (auto m = interaction::menuModeFromName(text)) return *m;
  return makeError(what + ": '" + text + "' is not one of dwell, switch, gesture");
}

bool isViewerKey(const std::string& key) {
  static const char* const kKeys[] = {"C", "B", "G", "R", "M", "V", "P", "A"};
  return std::any_of(std::begin(kKeys), std::end(kKeys), [&](const char* k) { return key == k; });
}

Status parseViewerConfig(std::string_view text, const std::string& sourceName, const fs::path& baseDir,
                         ViewerConfig& c) {
  auto doc = parseTomlDocument(text, sourceName);
  if (!doc) return doc.error();
  const toml::table& root = *doc;

  TableReader top(sourceName, "", baseDir);
  top.path("source", c.source);
  top.path("calibration", c.calibration);
  top.path("tools", c.tools);
  top.text("pointer_tool", c.pointerTool);
  top.path("scans", c.scans);
  top.path("volume", c.volume);
  top.custom("mode", [&](const toml::node& n) -> Status {
    auto v = n.value<std::string>();
    if (!n.is_string() || !v || (*v != "cube" && *v != "contour"))
      return top.err("mode", "expected \"cube\" or \"contour\"");
    c.mode = *v;
    return {};
  });
  TableReader sw(sourceName, "switch.", baseDir);
  sw.text("source", c.switchSource);
  TableReader cube(sourceName, "cube.", baseDir);
  cube.custom("centre_mm", [&](const toml::node& n) -> Status {
    const toml::array* a = n.as_array();
    if (!a || a->size() != 3) return cube.err("centre_mm", "expected [x, y, z]");
    for (std::size_t i = 0; i < 3; ++i) {
      auto v = (*a)[i].value<double>();
      if (!v || !std::isfinite(*v)) return cube.err("centre_mm", "expected three finite numbers");
      c.cube.centreMm[i] = *v;
    }
    if (c.cube.centreMm[2] <= 0) return cube.err("centre_mm", "z must be in front of the camera (> 0)");
    return {};
  });
  cube.number("side_mm", 5, 500, c.cube.sideMm);
  TableReader contour(sourceName, "contour.", baseDir);
  contour.custom("refine", [&](const toml::node& n) -> Status {
    auto v = n.value<std::string>();
    const auto method = v ? interaction::contourRefineFromName(*v) : std::nullopt;
    if (!n.is_string() || !method) return contour.err("refine", "expected \"snake\" or \"none\"");
    c.contour.method = *method;
    return {};
  });
  interaction::ActiveContourParams& snake = c.contour.snake;
  contour.number("alpha", 0, 10, snake.alpha);
  contour.number("beta", 0, 10, snake.beta);
  contour.number("kappa", 0, 10, snake.kappa);
  contour.number("balloon", -2, 2, snake.balloon);
  contour.number("anchor_weight", 0, 10, snake.anchorWeight);
  contour.custom("sigmas", [&](const toml::node& n) -> Status {
    const toml::array* a = n.as_array();
    if (!a || a->empty()) return contour.err("sigmas", "expected [σ, ...] (px, coarse to fine)");
    std::vector<double> sigmas;
    for (const toml::node& item : *a) {
      auto v = item.value<double>();
      if (!item.is_number() || !v || !std::isfinite(*v) || *v < 0.5 || *v > 20)
        return contour.err("sigmas", "expected numbers in [0.5, 20] px");
      sigmas.push_back(*v);
    }
    snake.sigmas = sigmas;
    return {};
  });
  contour.integer("max_iterations", 1, 10'000,
                  [&](std::int64_t v) { snake.maxIterationsPerPass = static_cast<int>(v); });
  TableReader overlays(sourceName, "overlays.", baseDir);
  overlays.flag("markers", c.overlays.markers);
  overlays.flag("status", c.overlays.status);
  overlays.flag("volume", c.overlays.volume);
  TableReader run(sourceName, "run.", baseDir);
  run.path("out", c.out);
  run.path("events", c.events);
  run.integer("frames", 0, 100'000'000, [&](std::int64_t v) { c.frames = v; });
  run.flag("headless", c.headless);
  run.flag("lockstep", c.lockstep);
  run.flag("realtime", c.realtime);
  run.flag("video", c.video);
  run.flag("loop", c.loop);
  run.flag("predict", c.predict);
  run.number("fps", 0.1, 1000, c.fps);
  run.integer("width", 0, 16384, [&](std::int64_t v) { c.width = static_cast<int>(v); });
  run.integer("height", 0, 16384, [&](std::int64_t v) { c.height = static_cast<int>(v); });
  run.custom("key", [&](const toml::node& n) -> Status {
    const toml::array* a = n.as_array();
    if (!a) return run.err("key", "expected an array of tables [[run.key]] with t and key");
    double lastT = -1;
    for (const toml::node& item : *a) {
      const toml::table* t = item.as_table();
      if (!t) return run.err("key", "expected tables with t and key");
      ScriptedKey k;
      TableReader kr(sourceName, "run.key.", baseDir);
      kr.number("t", 0, 1e7, k.tS);
      kr.text("key", k.key);
      if (auto st = kr.read(*t); !st) return st;
      if (!t->contains("t") || !t->contains("key")) return run.err("key", "each entry needs t and key");
      if (!isViewerKey(k.key))
        return run.err("key", "'" + k.key + "' is not a viewer key (C, B, G, R, M, V, P, A)");
      if (k.tS < lastT) return run.err("key", "entries must be in time order");
      lastT = k.tS;
      c.keys.push_back(k);
    }
    return {};
  });
  run.integer("scan_width", 16, 8192, [&](std::int64_t v) { c.scanWidth = static_cast<int>(v); });
  run.integer("scan_height", 16, 8192, [&](std::int64_t v) { c.scanHeight = static_cast<int>(v); });

  const std::map<std::string, const TableReader*> tables = {
      {"switch", &sw}, {"cube", &cube}, {"contour", &contour}, {"overlays", &overlays}, {"run", &run}};
  toml::table scalars;
  for (const auto& [k, node] : root) {
    const std::string key(k.str());
    if (key == "menu") {
      const toml::table* sub = node.as_table();
      if (!sub) return top.err(key, "expected a table [menu]");
      auto m = interaction::parseMenuConfig(*sub, sourceName);
      if (!m) return m.error();
      c.menu = *m;
      toml::table wrapped;  // the layout as read, for toToml
      wrapped.insert("menu", *sub);
      std::ostringstream os;
      os << wrapped;
      c.menuToml = os.str();
      continue;
    }
    auto t = tables.find(key);
    if (t == tables.end()) {
      scalars.insert(k, node);
      continue;
    }
    const toml::table* sub = node.as_table();
    if (!sub) return top.err(key, "expected a table [" + key + "]");
    if (auto st = t->second->read(*sub); !st) return st;
  }
  return top.read(scalars);
}

Status loadViewerConfig(const fs::path& path, ViewerConfig& config) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return makeError(path.string() + ": is a directory, not a TOML file");
  if (!fs::exists(path, ec)) return makeError(path.string() + ": no such file");
  auto text = readTextFile(path);
  if (!text) return makeError(path.string() + ": cannot be read");
  return parseViewerConfig(*text, path.string(), path.parent_path(), config);
}

namespace {

// toml++'s printing without its multi-line, literal and real-tab string forms: every string is
// one escaped basic string. TOML drops the newline right after an opening """, so a value that
// starts with one would not read back the same.
constexpr toml::format_flags kPrintFlags =
    toml::toml_formatter::default_flags &
    ~(toml::format_flags::allow_multi_line_strings | toml::format_flags::allow_literal_strings |
      toml::format_flags::allow_real_tabs_in_strings);

// A double as a TOML float that reads back as the same double: the shortest round-trip form,
// with ".0" added where that form has neither a point nor an exponent. TOML reads such text as an
// integer, which would lose a negative zero ("-0" is the integer 0) and refuse a value past 64 bits
// ("3333333333333333508096").
std::string tomlNumber(double v) {
  std::string s = roundTripText(v);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

// The [menu] table as read (every layout key kept) with the effective mode, or only the mode.
std::string menuSection(const ViewerConfig& c) {
  const std::string mode(interaction::menuModeName(c.menu.mode));
  toml::table root;
  if (!c.menuToml.empty()) {
    auto parsed = parseTomlDocument(c.menuToml, "menu");  // toml++'s own printing: always parses
    if (parsed) root = std::move(*parsed);
  }
  if (!root["menu"].is_table()) root.insert_or_assign("menu", toml::table{});
  root["menu"].as_table()->insert_or_assign("mode", mode);
  std::ostringstream os;
  os << toml::toml_formatter{root, kPrintFlags} << "\n\n";
  return os.str();
}

std::string contourSection(const interaction::ContourRefineParams& p) {
  std::ostringstream os;
  os << "[contour]\nrefine = \"" << interaction::contourRefineName(p.method)
     << "\"\nalpha = " << tomlNumber(p.snake.alpha) << "\nbeta = " << tomlNumber(p.snake.beta)
     << "\nkappa = " << tomlNumber(p.snake.kappa) << "\nballoon = " << tomlNumber(p.snake.balloon)
     << "\nanchor_weight = " << tomlNumber(p.snake.anchorWeight) << "\nsigmas = [";
  for (std::size_t i = 0; i < p.snake.sigmas.size(); ++i)
    os << (i ? ", " : "") << tomlNumber(p.snake.sigmas[i]);
  os << "]\nmax_iterations = " << p.snake.maxIterationsPerPass << "\n\n";
  return os.str();
}

}  // namespace

std::string toToml(const ViewerConfig& c) {
  auto q = [](const std::string& s) {
    std::ostringstream os;
    os << toml::toml_formatter{toml::value<std::string>(s), kPrintFlags};
    return os.str();
  };
  auto b = [](bool v) { return v ? "true" : "false"; };
  std::ostringstream os;
  os << "source = " << q(c.source) << "\n"
     << "calibration = " << q(c.calibration) << "\n"
     << "tools = " << q(c.tools) << "\n"
     << "pointer_tool = " << q(c.pointerTool) << "\n"
     << "scans = " << q(c.scans) << "\n"
     << "volume = " << q(c.volume) << "\n"
     << "mode = " << q(c.mode) << "\n\n"
     << "[cube]\ncentre_mm = [" << tomlNumber(c.cube.centreMm[0]) << ", " << tomlNumber(c.cube.centreMm[1])
     << ", " << tomlNumber(c.cube.centreMm[2]) << "]\nside_mm = " << tomlNumber(c.cube.sideMm) << "\n\n"
     << contourSection(c.contour) << "[switch]\nsource = " << q(c.switchSource) << "\n\n"
     << menuSection(c) << "[overlays]\nmarkers = " << b(c.overlays.markers)
     << "\nstatus = " << b(c.overlays.status) << "\nvolume = " << b(c.overlays.volume) << "\n\n"
     << "[run]\nout = " << q(c.out) << "\nevents = " << q(c.events) << "\nframes = " << c.frames
     << "\nheadless = " << b(c.headless) << "\nlockstep = " << b(c.lockstep)
     << "\nrealtime = " << b(c.realtime) << "\nvideo = " << b(c.video) << "\nloop = " << b(c.loop)
     << "\npredict = " << b(c.predict) << "\nfps = " << tomlNumber(c.fps) << "\nwidth = " << c.width
     << "\nheight = " << c.height << "\nscan_width = " << c.scanWidth << "\nscan_height = " << c.scanHeight
     << "\n";
  for (const ScriptedKey& k : c.keys)
    os << "\n[[run.key]]\nt = " << tomlNumber(k.tS) << "\nkey = " << q(k.key) << "\n";
  return os.str();
}

Status validate(const ViewerConfig& c) {
  if (c.source.empty())
    return makeError("SOURCE: no source given (on the command line or as source in the config)");
  if (c.tools.empty())
    return makeError("--tools: no tools file given (on the command line or as tools in the config)");
  if (c.headless && c.video && c.out.empty())
    return makeError("--out: a headless run needs an output folder (or --no-video)");
  if (c.lockstep && c.realtime) return makeError("--realtime: contradicts --lockstep (choose one)");
  if (!c.keyframes.empty() && (!c.headless || !c.video))
    return makeError("--keyframes: needs --headless with its video outputs (not --no-video)");
  if (!c.keyframes.empty() && c.frames > 0 && c.keyframes.back() >= c.frames)
    return makeError("--keyframes: frame " + std::to_string(c.keyframes.back()) + " is not within --frames " +
                     std::to_string(c.frames) + " (frames are numbered from 0)");
  if (!c.record.empty())
    if (auto dir = recordingTarget(c.record); !dir) return dir.error();
  return {};
}

}  // namespace ts::viewer
