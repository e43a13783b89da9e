#include "app/interaction/menu_config.hpp"

#include <array>
#include <functional>
#include <initializer_list>
#include <utility>

namespace ts::interaction {

namespace {

// Translucent so that the surgical site stays visible under the ring (§4.2).
constexpr float kFillAlpha = 0.35f;
constexpr std::size_t kMaxSectors = 12;

MenuItem item(std::string label, ItemAction action, std::string category, Rgba colour) {
  return MenuItem{std::move(label), action, std::move(category), colour};
}

const Rgba kMriColour{0.25f, 0.55f, 1.0f, kFillAlpha};
const Rgba kCtColour{0.2f, 0.8f, 0.4f, kFillAlpha};
const Rgba kXRayColour{1.0f, 0.75f, 0.2f, kFillAlpha};
const Rgba kExitColour{0.9f, 0.25f, 0.25f, kFillAlpha};
const Rgba kStepColour{0.6f, 0.6f, 0.9f, kFillAlpha};
const Rgba kBackColour{0.7f, 0.7f, 0.7f, kFillAlpha};

// MRI at 12, CT at 3, X-Ray at 6, Exit at 9 o'clock.
SectorRing mainRing() {
  return SectorRing{-90,
                    {item("MRI", ItemAction::OpenCategory, "MRI", kMriColour),
                     item("CT", ItemAction::OpenCategory, "CT", kCtColour),
                     item("X-Ray", ItemAction::OpenCategory, "X-Ray", kXRayColour),
                     item("Exit", ItemAction::Exit, "", kExitColour)}};
}

// Previous upper left (210°), Next upper right (330°), Back at 6 o'clock (90°).
SectorRing submenuRing() {
  return SectorRing{
      210,
      {item("Previous", ItemAction::Previous, "", kStepColour),
       item("Next", ItemAction::Next, "", kStepColour), item("Back", ItemAction::Back, "", kBackColour)}};
}

struct ActionName {
  const char* name;
  ItemAction action;
};
constexpr std::array<ActionName, 5> kActions{{{"open", ItemAction::OpenCategory},
                                              {"exit", ItemAction::Exit},
                                              {"previous", ItemAction::Previous},
                                              {"next", ItemAction::Next},
                                              {"back", ItemAction::Back}}};

// Reads the keys of one table into fields; any other key is an error.
class TableReader {
 public:
  TableReader(const toml::table& table, std::string source, std::string prefix)
      : table_(table), source_(std::move(source)), prefix_(std::move(prefix)) {}

  [[nodiscard]] Error error(const std::string& key, const std::string& why) const {
    return makeError(source_ + ": " + prefix_ + key + ": " + why);
  }
  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] std::string path(const std::string& key) const { return prefix_ + key; }

  Status unknownKeys(std::initializer_list<const char*> known) const {
    for (auto&& [k, v] : table_) {
      (void)v;
      bool ok = false;
      for (const char* name : known) ok = ok || k.str() == name;
      if (!ok) return error(std::string(k.str()), "unknown key");
    }
    return {};
  }

  // Leaves `out` alone when the key is absent.
  Status number(const char* key, double lo, double hi, double& out) const {
    const toml::node* n = table_.get(key);
    if (!n) return {};
    if (!n->is_number()) return error(key, "expected a number");
    const double v = n->value<double>().value_or(0);
    if (!(v >= lo && v <= hi))
      return error(
          key, std::to_string(v) + " out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    out = v;
    return {};
  }

  Status text(const char* key, std::string& out) const {
    const toml::node* n = table_.get(key);
    if (!n) return {};
    if (!n->is_string()) return error(key, "expected a string");
    out = *n->value<std::string>();
    return {};
  }

  [[nodiscard]] const toml::node* get(const char* key) const { return table_.get(key); }

 private:
  const toml::table& table_;
  std::string source_;
  std::string prefix_;
};

#define TS_TRY(expr)                                \
  do {                                              \
    if (Status s_ = (expr); !s_) return s_.error(); \
  } while (0)

Status readColour(const TableReader& r, Rgba& out) {
  const toml::node* n = r.get("colour");
  if (!n) return {};
  const toml::array* a = n->as_array();
  if (!a || (a->size() != 3 && a->size() != 4))
    return r.error("colour", "expected [r, g, b] or [r, g, b, a]");
  std::array<float, 4> c{1, 1, 1, kFillAlpha};
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::optional<double> v = (*a)[i].value<double>();
    if (!(*a)[i].is_number() || !v || *v < 0 || *v > 1)
      return r.error("colour", "components must be numbers in [0, 1]");
    c[i] = static_cast<float>(*v);
  }
  out = Rgba{c[0], c[1], c[2], c[3]};
  return {};
}

Result<MenuItem> readItem(const toml::node& node, const TableReader& parent, const std::string& key,
                          std::size_t index) {
  const std::string at = key + "[" + std::to_string(index) + "]";
  const toml::table* t = node.as_table();
  if (!t) return parent.error(at, "expected a table");
  const TableReader r(*t, parent.source(), parent.path(at) + ".");
  TS_TRY(r.unknownKeys({"label", "action", "category", "colour"}));
  MenuItem out;
  if (!r.get("label")) return r.error("label", "missing");
  TS_TRY(r.text("label", out.label));
  std::string action = "open";
  TS_TRY(r.text("action", action));
  bool known = false;
  for (const ActionName& a : kActions)
    if (action == a.name) {
      out.action = a.action;
      known = true;
    }
  if (!known) return r.error("action", "unknown action '" + action + "' (open, exit, previous, next, back)");
  out.category = out.label;
  TS_TRY(r.text("category", out.category));
  TS_TRY(readColour(r, out.colour));
  return out;
}

// A ring's first_centre_deg and, if given, its whole item list under `itemsKey`.
Status readRing(const TableReader& r, const char* itemsKey, SectorRing& ring) {
  TS_TRY(r.number("first_centre_deg", -360, 360, ring.firstCentreDeg));
  const toml::node* n = r.get(itemsKey);
  if (!n) return {};
  const toml::array* a = n->as_array();
  if (!a || a->empty() || a->size() > kMaxSectors)
    return r.error(itemsKey,
                   "expected 1 to " + std::to_string(kMaxSectors) + " [[" + r.path(itemsKey) + "]] tables");
  ring.items.clear();
  for (std::size_t i = 0; i < a->size(); ++i) {
    Result<MenuItem> it = readItem((*a)[i], r, itemsKey, i);
    if (!it) return it.error();
    ring.items.push_back(*it);
  }
  return {};
}

Status readRingParams(const TableReader& t, RingParams& ring) {
  TS_TRY(t.unknownKeys(
      {"band_inner", "band_outer", "dwell_s", "switch_debounce_s", "first_centre_deg", "item"}));
  TS_TRY(t.number("band_inner", 0.05, 1.5, ring.bandInnerFrac));
  TS_TRY(t.number("band_outer", 0.05, 1.5, ring.bandOuterFrac));
  if (!(ring.bandInnerFrac < ring.bandOuterFrac)) return t.error("band_outer", "must exceed band_inner");
  TS_TRY(t.number("dwell_s", 0.05, 10, ring.dwellS));
  TS_TRY(t.number("switch_debounce_s", 0, 2, ring.switchDebounceS));
  return readRing(t, "item", ring.main);
}

Status readSubmenu(const TableReader& t, SectorRing& submenu) {
  TS_TRY(t.unknownKeys({"first_centre_deg", "item"}));
  return readRing(t, "item", submenu);
}

Status readGestureParams(const TableReader& t, GestureParams& g) {
  TS_TRY(t.unknownKeys({"cross_hold_s", "region_dwell_s", "central_disc", "cross_near_centre",
                        "cross_min_angle_deg", "scissors_role", "first_centre_deg", "region"}));
  TS_TRY(t.number("cross_hold_s", 0.05, 10, g.crossHoldS));
  TS_TRY(t.number("region_dwell_s", 0.05, 10, g.regionDwellS));
  TS_TRY(t.number("central_disc", 0.05, 0.95, g.centralDiscFrac));
  TS_TRY(t.number("cross_near_centre", 0.01, 1, g.crossNearCentreFrac));
  TS_TRY(t.number("cross_min_angle_deg", 1, 90, g.crossMinAngleDeg));
  TS_TRY(t.text("scissors_role", g.scissorsRole));
  return readRing(t, "region", g.regions);
}

// Calls read with a reader over the sub-table `key` if present.
Status subTable(const TableReader& r, const char* key,
                const std::function<Status(const TableReader&)>& read) {
  const toml::node* n = r.get(key);
  if (!n) return {};
  const toml::table* t = n->as_table();
  if (!t) return r.error(key, "expected a table");
  return read(TableReader(*t, r.source(), r.path(key) + "."));
}

}  // namespace

std::string_view menuModeName(MenuMode mode) {
  switch (mode) {
    case MenuMode::Dwell:
      return "dwell";
    case MenuMode::Switch:
      return "switch";
    case MenuMode::Gesture:
      return "gesture";
  }
  return "dwell";
}

std::optional<MenuMode> menuModeFromName(std::string_view name) {
  for (MenuMode m : {MenuMode::Dwell, MenuMode::Switch, MenuMode::Gesture})
    if (menuModeName(m) == name) return m;
  return std::nullopt;
}

MenuConfig MenuConfig::defaults() {
  MenuConfig c;
  c.ring.main = mainRing();
  c.ring.submenu = submenuRing();
  c.gesture.regions = mainRing();
  return c;
}

Result<MenuConfig> parseMenuConfig(const toml::table& menuTable, const std::string& sourceName) {
  MenuConfig c = MenuConfig::defaults();
  const TableReader r(menuTable, sourceName, "menu.");
  TS_TRY(r.unknownKeys({"mode", "pointer_tool", "pointer_role", "hysteresis_deg", "hysteresis_px",
                        "lost_timeout_s", "status_show_s", "ring", "submenu", "gesture"}));
  std::string mode(menuModeName(c.mode));
  TS_TRY(r.text("mode", mode));
  if (!menuModeFromName(mode)) return r.error("mode", "unknown mode '" + mode + "' (dwell, switch, gesture)");
  c.mode = *menuModeFromName(mode);
  TS_TRY(r.text("pointer_tool", c.pointerTool));
  TS_TRY(r.text("pointer_role", c.pointerRole));
  TS_TRY(r.number("hysteresis_deg", 0, 20, c.hysteresisDeg));
  TS_TRY(r.number("hysteresis_px", 0, 50, c.hysteresisPx));
  TS_TRY(r.number("lost_timeout_s", 0, 5, c.lostTimeoutS));
  TS_TRY(r.number("status_show_s", 0, 60, c.statusShowS));
  TS_TRY(subTable(r, "ring", [&](const TableReader& t) { return readRingParams(t, c.ring); }));
  TS_TRY(subTable(r, "submenu", [&](const TableReader& t) { return readSubmenu(t, c.ring.submenu); }));
  TS_TRY(subTable(r, "gesture", [&](const TableReader& t) { return readGestureParams(t, c.gesture); }));
  return c;
}

#undef TS_TRY

}  // namespace ts::interaction
