#include "app/viewer/replay_source.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "app/frames/recording_source.hpp"
#include "app/toml_document.hpp"
#include "core/text_file.hpp"

namespace ts::viewer {

namespace fs = std::filesystem;

namespace {

// A frame's stamp read back from switch.csv is the one frames.csv holds; the
// viewer asks at timeMs / 1000 * 1000, which may differ from it in the last bit.
constexpr double kStampToleranceMs = 1e-6;

}  // namespace

Result<RecordedSwitch> RecordedSwitch::load(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return makeError(file.string() + ": cannot be read");
  RecordedSwitch s;
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    if (++lineNo == 1 || line.empty()) continue;
    std::istringstream is(line);
    std::string index, t, b1, b2, link;
    std::getline(is, index, ',');
    std::getline(is, t, ',');
    std::getline(is, b1, ',');
    std::getline(is, b2, ',');
    std::getline(is, link, ',');
    auto flag = [](const std::string& v) { return v == "0" || v == "1"; };
    double tMs = 0;
    try {
      std::size_t used = 0;
      tMs = std::stod(t, &used);
      if (used != t.size()) throw std::invalid_argument(t);
    } catch (const std::exception&) {
      return makeError(file.string() + ":" + std::to_string(lineNo) + ": t_ms: not a number");
    }
    if (!flag(b1) || !flag(b2) || !flag(link))
      return makeError(file.string() + ":" + std::to_string(lineNo) +
                       ": button1,button2,link: expected 0 or 1");
    interaction::SwitchState st;
    st.button1 = b1 == "1";
    st.button2 = b2 == "1";
    st.linkOk = link == "1";
    s.samples_.emplace_back(tMs, st);
  }
  if (s.samples_.empty()) return makeError(file.string() + ": no frames recorded");
  return s;
}

interaction::SwitchState RecordedSwitch::stateAt(double tMs) const {
  auto it = std::upper_bound(samples_.begin(), samples_.end(), tMs + kStampToleranceMs,
                             [](double t, const auto& s) { return t < s.first; });
  if (it == samples_.begin()) return samples_.front().second;
  return std::prev(it)->second;
}

Result<RecordingManifest> readRecordingManifest(const fs::path& dir) {
  const fs::path file = dir / RecordingFiles::kManifest;
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    return makeError("--replay: " + dir.string() + ": no such recording folder");
  if (!fs::exists(file, ec))
    return makeError(file.string() + ": missing (not a recording, or an unfinished one)");
  const auto text = readTextFile(file);
  if (!text) return makeError(file.string() + ": cannot be read");
  auto parsed = parseTomlDocument(*text, file.string());
  if (!parsed) return parsed.error();
  const toml::table t = std::move(*parsed);
  RecordingManifest m;
  if (t["format"].value<std::int64_t>() != 1) return makeError(file.string() + ": format: expected 1");
  auto source = t["source"].value<std::string>();
  auto fps = t["fps"].value<double>();
  if (!source) return makeError(file.string() + ": source: missing");
  if (!fps || !(*fps > 0)) return makeError(file.string() + ": fps: expected a positive rate");
  m.source = *source;
  m.fps = *fps;
  m.frames = t["frames"].value_or<std::int64_t>(0);
  m.video = t["video"].value_or<std::string>("png");
  return m;
}

Result<ViewerSource> openReplaySource(const fs::path& dir) {
  auto manifest = readRecordingManifest(dir);
  if (!manifest) return manifest.error();
  auto frames = frames::RecordingSource::open(dir, manifest->fps);
  if (!frames) return frames.error();
  auto sw = RecordedSwitch::load(dir / RecordingFiles::kSwitch);
  if (!sw) return sw.error();
  ViewerSource s;
  s.frames = std::move(*frames);
  s.switchAt = [sw = std::move(*sw)](double tS) { return sw.stateAt(1000.0 * tS); };
  s.loggedSource = manifest->source;
  return s;
}

Status loadReplayConfig(const fs::path& dir, ViewerConfig& config) {
  if (auto m = readRecordingManifest(dir); !m) return m.error();
  if (auto st = loadViewerConfig(dir / RecordingFiles::kConfig, config); !st) return st;
  config.source = std::string(kReplayScheme) + dir.string();
  config.lockstep = true;
  config.switchSource = "auto";
  config.out.clear();
  config.events.clear();
  config.record.clear();
  return {};
}

}  // namespace ts::viewer
