#include "app/report/session_report.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/text_file.hpp"

namespace ts::report {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kSessionLogName = "events.jsonl";  // inside a --record or --out folder

std::string text(const json& e, const char* key) {
  const auto it = e.find(key);
  return it != e.end() && it->is_string() ? it->get<std::string>() : std::string();
}
double number(const json& e, const char* key) {
  const auto it = e.find(key);
  return it != e.end() && it->is_number() ? it->get<double>() : 0.0;
}

std::string fixed(double v, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// Left-aligned columns two spaces apart, a header row and a summary line.
class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header) { rows_.push_back(std::move(header)); }
  void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  [[nodiscard]] std::string str() const {
    std::vector<std::size_t> width;
    for (const auto& r : rows_)
      for (std::size_t i = 0; i < r.size(); ++i) {
        if (width.size() <= i) width.push_back(0);
        width[i] = std::max(width[i], r[i].size());
      }
    std::ostringstream os;
    for (const auto& r : rows_) {
      std::string line;
      for (std::size_t i = 0; i < r.size(); ++i)
        line += r[i] + (i + 1 < r.size() ? std::string(width[i] - r[i].size() + 2, ' ') : "");
      os << line << '\n';
    }
    return os.str();
  }

 private:
  std::vector<std::vector<std::string>> rows_;
};

// "mean 1.033 s, median 1.033 s, n = 3" over the trials' times.
template <typename Trial>
std::string timeSummary(const std::vector<Trial>& trials) {
  std::vector<double> s;
  for (const Trial& t : trials) s.push_back(t.seconds());
  std::sort(s.begin(), s.end());
  double mean = 0;
  for (double v : s) mean += v / static_cast<double>(s.size());
  const std::size_t n = s.size();
  const double median = n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
  return "mean " + fixed(mean, 3) + " s, median " + fixed(median, 3) + " s, n = " + std::to_string(n) + "\n";
}

}  // namespace

Result<SessionTrials> parseSessionEvents(std::string_view jsonLines, const std::string& sourceName) {
  SessionTrials out;
  std::map<std::string, double> enteredAt;  // item -> t of its latest menu_entered
  double firstSeedS = -1, recognisedS = -1;
  std::vector<CubeTrial> held;  // grabbed, not yet released (one per tool at most)
  std::size_t lineNo = 0, pos = 0;
  while (pos < jsonLines.size()) {
    const std::size_t end = std::min(jsonLines.find('\n', pos), jsonLines.size());
    const std::string_view line = jsonLines.substr(pos, end - pos);
    pos = end + 1;
    ++lineNo;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    const std::string where = sourceName + ":" + std::to_string(lineNo);
    const json e = json::parse(line, nullptr, false);
    if (e.is_discarded() || !e.is_object()) return makeError(where + ": not a JSON object");
    if (!e.contains("t") || !e["t"].is_number() || !e.contains("type") || !e["type"].is_string())
      return makeError(where + ": expected the fields t (number) and type (string)");
    const double t = e["t"].get<double>();
    const std::string type = e["type"].get<std::string>();
    ++out.events;
    out.streamSeconds = std::max(out.streamSeconds, t);
    if (type == "menu_entered") {
      enteredAt[text(e, "item")] = t;
    } else if (type == "menu_activated") {
      const auto it = enteredAt.find(text(e, "item"));
      if (it == enteredAt.end()) continue;  // activated without entering (not a pointing trial)
      out.menu.push_back({it->first, text(e, "path"), text(e, "mode"), it->second, t});
      enteredAt.erase(it);
    } else if (type == "gesture") {
      recognisedS = t;
    } else if (type == "region_selected" && recognisedS >= 0) {
      out.gestures.push_back({text(e, "item"), recognisedS, t});
      recognisedS = -1;
    } else if (type == "seed_added") {
      if (firstSeedS < 0) firstSeedS = t;
    } else if (type == "contour_closed") {
      ContourTrial c;
      const double seeds = number(e, "seeds");
      if (!(seeds >= 0 && seeds <= std::numeric_limits<int>::max()))
        return makeError(where + ": seeds: expected a count of seeds");
      c.seeds = static_cast<int>(seeds);
      c.areaPx = number(e, "area_px");
      c.areaMm2 = number(e, "area_mm2");
      c.trigger = text(e, "trigger");
      c.firstSeedS = firstSeedS >= 0 ? firstSeedS : t;
      c.closedS = e.contains("closed_t") ? number(e, "closed_t") : t;  // a refined contour is logged later
      out.contours.push_back(c);
      firstSeedS = -1;
    } else if (type == "cube_grabbed") {
      CubeTrial c;
      c.tool = text(e, "tool");
      c.point = text(e, "point");
      c.motion = text(e, "motion");
      c.grabbedS = t;
      held.push_back(c);
    } else if (type == "cube_released") {
      const std::string tool = text(e, "tool");
      const auto it =
          std::find_if(held.begin(), held.end(), [&](const CubeTrial& c) { return c.tool == tool; });
      if (it == held.end()) continue;
      it->releasedS = t;
      it->reason = text(e, "reason");
      out.cube.push_back(*it);
      held.erase(it);
    }
  }
  return out;
}

Result<SessionTrials> readSessionEvents(const fs::path& fileOrFolder) {
  std::error_code ec;
  const fs::path file = fs::is_directory(fileOrFolder, ec) ? fileOrFolder / kSessionLogName : fileOrFolder;
  if (!fs::exists(file, ec)) return makeError(file.string() + ": no such file");
  auto text = readTextFile(file);
  if (!text) return makeError(file.string() + ": cannot be read");
  return parseSessionEvents(*text, file.string());
}

std::string formatSessionReport(const SessionTrials& s) {
  std::ostringstream os;
  os << "session: " << s.events << " events, " << fixed(s.streamSeconds, 3) << " s of stream\n";
  os << "\nMenu activations (thesis tables 4.3, 4.4): time from the tip entering the sector\n";
  if (s.menu.empty())
    os << "none\n";
  else {
    TextTable t({"trial", "item", "path", "mode", "entered (s)", "activated (s)", "time (s)"});
    for (std::size_t i = 0; i < s.menu.size(); ++i) {
      const MenuTrial& m = s.menu[i];
      t.add({std::to_string(i + 1), m.item, m.path, m.mode, fixed(m.enteredS, 3), fixed(m.activatedS, 3),
             fixed(m.seconds(), 3)});
    }
    os << t.str() << timeSummary(s.menu);
  }
  os << "\nCross gestures (thesis table 4.2): time from the cross recognised to a region selected\n";
  if (s.gestures.empty())
    os << "none\n";
  else {
    TextTable t({"trial", "region", "recognised (s)", "selected (s)", "time (s)"});
    for (std::size_t i = 0; i < s.gestures.size(); ++i) {
      const GestureTrial& g = s.gestures[i];
      t.add({std::to_string(i + 1), g.region, fixed(g.recognisedS, 3), fixed(g.selectedS, 3),
             fixed(g.seconds(), 3)});
    }
    os << t.str() << timeSummary(s.gestures);
  }
  os << "\nContours (thesis tables 3.2, 3.3): seeds, area, time from the first seed to the close\n";
  if (s.contours.empty())
    os << "none\n";
  else {
    TextTable t({"trial", "seeds", "area (px)", "area (mm^2)", "trigger", "first seed (s)", "closed (s)",
                 "time (s)"});
    for (std::size_t i = 0; i < s.contours.size(); ++i) {
      const ContourTrial& c = s.contours[i];
      t.add({std::to_string(i + 1), std::to_string(c.seeds), fixed(c.areaPx, 0), fixed(c.areaMm2, 1),
             c.trigger, fixed(c.firstSeedS, 3), fixed(c.closedS, 3), fixed(c.seconds(), 3)});
    }
    os << t.str() << timeSummary(s.contours);
  }
  os << "\nCube manipulations: duration from the grab to the release\n";
  if (s.cube.empty())
    os << "none\n";
  else {
    TextTable t(
        {"trial", "tool", "point", "motion", "grabbed (s)", "released (s)", "time (s)", "released by"});
    for (std::size_t i = 0; i < s.cube.size(); ++i) {
      const CubeTrial& c = s.cube[i];
      t.add({std::to_string(i + 1), c.tool, c.point, c.motion, fixed(c.grabbedS, 3), fixed(c.releasedS, 3),
             fixed(c.seconds(), 3), c.reason});
    }
    os << t.str() << timeSummary(s.cube);
  }
  return os.str();
}

}  // namespace ts::report
