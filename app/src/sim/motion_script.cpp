#include "app/sim/motion_script.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <sstream>

#include "app/toml_document.hpp"
#include "app/toml_fields.hpp"
#include "core/text_file.hpp"

namespace ts::sim {

int MotionScript::frameCount() const { return std::max(1, static_cast<int>(std::lround(durationS * fps))); }

Keyframe poseAt(const ToolTrack& track, double t) {
  const auto& k = track.keyframes;
  if (k.empty()) return {};
  if (t <= k.front().t) return k.front();
  if (t >= k.back().t) return k.back();
  const auto hi =
      std::upper_bound(k.begin(), k.end(), t, [](double x, const Keyframe& f) { return x < f.t; });
  const Keyframe& b = *hi;
  const Keyframe& a = *(hi - 1);
  const double s = (t - a.t) / (b.t - a.t);
  Keyframe out;
  out.t = t;
  out.tip = a.tip + s * (b.tip - a.tip);
  out.entry = a.entry + s * (b.entry - a.entry);
  out.jawDeg = a.jawDeg + s * (b.jawDeg - a.jawDeg);
  out.switches = a.switches;
  return out;
}

namespace {

std::string quote(std::string_view s) { return "'" + std::string(s) + "'"; }

// Each table's fields are read through a TomlFields whose `where` names the
// table in messages: "script.toml: tool 0 'grasper': keyframe 2: tip: ...".

Result<Eigen::Vector3d> vec3(const TomlFields& w, const std::string& key) {
  const toml::node* n = w.table().get(key);
  if (!n) return w.error(key, "missing");
  const toml::array* a = n->as_array();
  if (!a) return w.error(key, "expected an array of 3 numbers");
  if (a->size() != 3) return w.error(key, "expected 3 numbers, got " + std::to_string(a->size()));
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    const toml::node* e = a->get(static_cast<std::size_t>(i));
    if (!e->is_number()) return w.error(key, "element " + std::to_string(i) + " is not a number");
    v[i] = *e->value<double>();
    if (!std::isfinite(v[i])) return w.error(key, "element " + std::to_string(i) + " is not finite");
  }
  return v;
}

Result<SceneOptions> parseScene(const TomlFields& w) {
  const toml::table& t = w.table();
  static const std::set<std::string> known{
      "noise_sigma",    "vignetting",    "fov_radius",         "motion_blur",
      "shutter",        "supersample",   "distortion",         "tissue",
      "jaws",           "auto_exposure", "light_reference_mm", "tissue_exposure_mm",
      "ambient",        "specular",      "shininess",          "seed",
      "breathing_mm",   "breathing_hz",  "vein_rgb",           "vein_strength",
      "subpixel_passes"};
  if (auto st = w.onlyKnownKeys(known); !st) return st.error();
  SceneOptions o;
#define TS_NUM(field, key, lo, hi)                                \
  {                                                               \
    auto v = w.number(key, lo, hi, static_cast<double>(o.field)); \
    if (!v) return v.error();                                     \
    o.field = static_cast<decltype(o.field)>(*v);                 \
  }
#define TS_BOOL(field, key)           \
  {                                   \
    auto v = w.boolean(key, o.field); \
    if (!v) return v.error();         \
    o.field = *v;                     \
  }
  TS_NUM(noiseSigma, "noise_sigma", 0.0, 50.0)
  TS_NUM(vignetting, "vignetting", 0.0, 1.0)
  TS_NUM(fovRadiusFrac, "fov_radius", 0.05, 2.0)
  TS_NUM(shutter, "shutter", 0.0, 1.0)
  TS_NUM(lightReferenceMm, "light_reference_mm", 1.0, 1000.0)
  TS_NUM(tissueExposureMm, "tissue_exposure_mm", 0.0, 1000.0)
  TS_NUM(ambient, "ambient", 0.0, 1.0)
  TS_NUM(specular, "specular", 0.0, 4.0)
  TS_NUM(shininess, "shininess", 1.0, 1000.0)
  TS_NUM(breathingMm, "breathing_mm", 0.0, 50.0)
  TS_NUM(breathingHz, "breathing_hz", 0.0, 10.0)
  TS_NUM(veinStrength, "vein_strength", 0.0, 1.0)
  TS_BOOL(distortion, "distortion")
  TS_BOOL(tissue, "tissue")
  TS_BOOL(jaws, "jaws")
  TS_BOOL(autoExposure, "auto_exposure")
#undef TS_NUM
#undef TS_BOOL
  if (t.get("vein_rgb")) {
    auto v = vec3(w, "vein_rgb");
    if (!v) return v.error();
    if (v->minCoeff() < 0.0 || v->maxCoeff() > 1.0) return w.error("vein_rgb", "values must lie in [0, 1]");
    o.veinRgb = *v;
  }
  auto motionBlur = w.integer("motion_blur", 1, 32, o.motionBlur);
  if (!motionBlur) return motionBlur.error();
  o.motionBlur = static_cast<int>(*motionBlur);
  auto supersample = w.integer("supersample", 1, 4, o.supersample);
  if (!supersample) return supersample.error();
  o.supersample = static_cast<int>(*supersample);
  auto passes = w.integer("subpixel_passes", std::numeric_limits<std::int64_t>::min(),
                          std::numeric_limits<std::int64_t>::max(), o.subpixelPasses);
  if (!passes) return passes.error();
  if (!isSubpixelPassCount(*passes))
    return w.error("subpixel_passes", "value " + std::to_string(*passes) + " is not 1, 2, 4 or 8");
  o.subpixelPasses = static_cast<int>(*passes);
  auto seed = w.integer("seed", 0, 0xffffffffLL, o.seed);
  if (!seed) return seed.error();
  o.seed = static_cast<std::uint32_t>(*seed);
  return o;
}

Result<Keyframe> parseKeyframe(const TomlFields& w) {
  const toml::table& t = w.table();
  static const std::set<std::string> known{"t", "tip", "entry", "jaw_deg", "switch"};
  if (auto st = w.onlyKnownKeys(known); !st) return st.error();
  Keyframe k;
  auto time = w.number("t", 0.0, 1e6);
  if (!time) return time.error();
  k.t = *time;
  auto tip = vec3(w, "tip");
  if (!tip) return tip.error();
  k.tip = *tip;
  auto entry = vec3(w, "entry");
  if (!entry) return entry.error();
  k.entry = *entry;
  if ((k.entry - k.tip).norm() < 1.0) return w.error("entry", "must be at least 1 mm from tip");
  auto jaw = w.number("jaw_deg", 0.0, 120.0);
  if (!jaw) return jaw.error();
  k.jawDeg = *jaw;
  const toml::node* s = t.get("switch");
  if (!s) return w.error("switch", "missing");
  const toml::array* a = s->as_array();
  if (!a || a->size() != 2) return w.error("switch", "expected an array of 2 booleans");
  for (std::size_t i = 0; i < 2; ++i) {
    if (!a->get(i)->is_boolean())
      return w.error("switch", "element " + std::to_string(i) + " is not a boolean");
    k.switches[i] = *a->get(i)->value<bool>();
  }
  return k;
}

// The tables of an optional array of tables `[[key]]` (none when absent).
Result<std::vector<const toml::table*>> tableArray(const TomlFields& w, const std::string& key) {
  std::vector<const toml::table*> out;
  const toml::node* n = w.table().get(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) return w.error(key, "expected [[" + key + "]] tables");
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::table* t = a->get(i)->as_table();
    if (!t) return makeError(w.where() + key + " " + std::to_string(i) + ": expected a table");
    out.push_back(t);
  }
  return out;
}

Result<Eigen::Vector3d> direction(const TomlFields& w, const std::string& key,
                                  const Eigen::Vector3d& fallback, bool zeroAllowed) {
  if (!w.table().get(key)) return fallback;
  auto v = vec3(w, key);
  if (!v) return v.error();
  if (!zeroAllowed && v->norm() < 1e-9) return w.error(key, "must not be the zero vector");
  return *v;
}

Result<Prop> parseProp(const TomlFields& w) {
  const toml::table& t = w.table();
  static const std::set<std::string> known{"shape", "centre", "axis", "x_axis", "size", "rgb"};
  if (auto st = w.onlyKnownKeys(known); !st) return st.error();
  Prop p;
  const toml::node* shape = t.get("shape");
  if (!shape) return w.error("shape", "missing");
  const std::string name = shape->value<std::string>().value_or("");
  if (name == "cylinder")
    p.shape = Prop::Shape::Cylinder;
  else if (name == "box")
    p.shape = Prop::Shape::Box;
  else if (name == "disc")
    p.shape = Prop::Shape::Disc;
  else
    return w.error("shape", "expected \"cylinder\", \"box\" or \"disc\"");
  auto centre = vec3(w, "centre");
  if (!centre) return centre.error();
  p.centre = *centre;
  auto axis = direction(w, "axis", p.axis, false);
  if (!axis) return axis.error();
  p.axis = axis->normalized();
  auto xAxis = direction(w, "x_axis", p.xAxis, true);
  if (!xAxis) return xAxis.error();
  if (xAxis->norm() > 1e-9 && xAxis->normalized().cross(p.axis).norm() < 1e-6)
    return w.error("x_axis", "must not be parallel to axis");
  p.xAxis = *xAxis;
  auto size = vec3(w, "size");
  if (!size) return size.error();
  // The extents the shape uses must be positive (a box may be flat: z = 0).
  const bool ok = p.shape == Prop::Shape::Box    ? size->x() > 0 && size->y() > 0 && size->z() >= 0
                  : p.shape == Prop::Shape::Disc ? size->x() > 0
                                                 : size->x() > 0 && size->z() > 0;
  if (!ok || size->minCoeff() < 0)
    return w.error("size", p.shape == Prop::Shape::Box ? "box: x, y must be > 0 and z >= 0 (mm)"
                           : p.shape == Prop::Shape::Disc
                               ? "disc: the diameter (first element) must be > 0 (mm)"
                               : "cylinder: diameter and length (first, third) must be > 0 (mm)");
  p.size = *size;
  if (t.get("rgb")) {
    auto rgb = vec3(w, "rgb");
    if (!rgb) return rgb.error();
    if (rgb->minCoeff() < 0.0 || rgb->maxCoeff() > 1.0) return w.error("rgb", "values must lie in [0, 1]");
    p.rgb = *rgb;
  }
  return p;
}

Result<Flash> parseFlash(const TomlFields& w, const MotionScript& s) {
  const toml::table& t = w.table();
  static const std::set<std::string> known{"tool", "frame", "radius_breadths", "offset_breadths", "peak"};
  if (auto st = w.onlyKnownKeys(known); !st) return st.error();
  Flash f;
  const toml::node* tool = t.get("tool");
  if (!tool) return w.error("tool", "missing");
  if (!tool->is_string()) return w.error("tool", "expected a string");
  f.tool = *tool->value<std::string>();
  if (std::none_of(s.tools.begin(), s.tools.end(), [&](const ToolTrack& k) { return k.name == f.tool; }))
    return w.error("tool", quote(f.tool) + " is not a [[tool]] of the script");
  auto frame = w.integer("frame", 0, s.frameCount() - 1);
  if (!frame) return frame.error();
  f.frame = static_cast<int>(*frame);
  auto radius = w.number("radius_breadths", 0.01, 10.0, f.radiusBreadths);
  if (!radius) return radius.error();
  f.radiusBreadths = *radius;
  auto offset = w.number("offset_breadths", -10.0, 10.0, f.offsetBreadths);
  if (!offset) return offset.error();
  f.offsetBreadths = *offset;
  auto peak = w.number("peak", 0.0, 1e5, f.peak);
  if (!peak) return peak.error();
  f.peak = *peak;
  return f;
}

// Tool i of the script (its [[tool]] table `tt`, null when not a table); `names`: the names so far.
Result<ToolTrack> parseToolTrack(const toml::table* tt, std::size_t i, const std::string& sourceName,
                                 std::set<std::string>& names) {
  const std::string toolWhere = sourceName + ": tool " + std::to_string(i);
  if (!tt) return makeError(toolWhere + ": expected a table");
  ToolTrack track;
  auto name = TomlFields(*tt, toolWhere + ": ").name("name");
  if (!name) return name.error();
  track.name = *name;
  const TomlFields tw(*tt, toolWhere + " " + quote(track.name) + ": ");
  if (!names.insert(track.name).second) return tw.error("name", "duplicate tool");
  if (auto st = tw.onlyKnownKeys({"name", "keyframes"}); !st) return st.error();
  const toml::node* kn = tt->get("keyframes");
  if (!kn) return tw.error("keyframes", "missing");
  const toml::array* ka = kn->as_array();
  if (!ka || ka->empty()) return tw.error("keyframes", "expected a non-empty array of tables");
  for (std::size_t j = 0; j < ka->size(); ++j) {
    const std::string keyframeWhere = tw.where() + "keyframe " + std::to_string(j) + ": ";
    const toml::table* kt = ka->get(j)->as_table();
    if (!kt) return makeError(keyframeWhere + "expected a table { t = ..., tip = [...], ... }");
    const TomlFields kw(*kt, keyframeWhere);
    auto k = parseKeyframe(kw);
    if (!k) return k.error();
    if (!track.keyframes.empty() && !(k->t > track.keyframes.back().t)) {
      std::ostringstream os;
      os << "must increase (" << k->t << " after " << track.keyframes.back().t << ")";
      return kw.error("t", os.str());
    }
    track.keyframes.push_back(*k);
  }
  return track;
}

}  // namespace

Result<MotionScript> parseMotionScript(std::string_view text, const std::string& sourceName) {
  auto parsed = parseTomlDocument(text, sourceName);
  if (!parsed) return parsed.error();
  const toml::table& root = *parsed;
  const TomlFields top(root, sourceName + ": ");
  static const std::set<std::string> known{"duration_s", "fps",   "width", "height",
                                           "tool",       "scene", "prop",  "flash"};
  if (auto st = top.onlyKnownKeys(known); !st) return st.error();
  MotionScript s;
  s.source = sourceName;
  auto dur = top.number("duration_s", 1e-3, 3600.0);
  if (!dur) return dur.error();
  s.durationS = *dur;
  auto fps = top.number("fps", 1.0, 1000.0);
  if (!fps) return fps.error();
  s.fps = *fps;
  for (const char* key : {"width", "height"}) {
    auto v = top.integer(key, 16, 8192);
    if (!v) return v.error();
    (std::string(key) == "width" ? s.width : s.height) = static_cast<int>(*v);
  }
  if (const toml::node* sc = root.get("scene")) {
    const toml::table* t = sc->as_table();
    if (!t) return top.error("scene", "expected a table");
    auto o = parseScene(TomlFields(*t, sourceName + ": scene: "));
    if (!o) return o.error();
    s.scene = *o;
  }
  auto props = tableArray(top, "prop");
  if (!props) return props.error();
  for (std::size_t i = 0; i < props->size(); ++i) {
    auto p = parseProp(TomlFields(*(*props)[i], sourceName + ": prop " + std::to_string(i) + ": "));
    if (!p) return p.error();
    s.props.push_back(*p);
  }
  // A static scene (props only, e.g. a calibration board) needs no tool.
  const toml::node* toolsNode = root.get("tool");
  if (!toolsNode && s.props.empty()) return top.error("tool", "missing (no [[tool]] entries)");
  if (toolsNode) {
    const toml::array* tools = toolsNode->as_array();
    if (!tools || tools->empty()) return top.error("tool", "expected [[tool]] entries");
    std::set<std::string> names;
    for (std::size_t i = 0; i < tools->size(); ++i) {
      auto track = parseToolTrack(tools->get(i)->as_table(), i, sourceName, names);
      if (!track) return track.error();
      s.tools.push_back(std::move(track).value());
    }
  }
  auto flashes = tableArray(top, "flash");
  if (!flashes) return flashes.error();
  for (std::size_t i = 0; i < flashes->size(); ++i) {
    auto f = parseFlash(TomlFields(*(*flashes)[i], sourceName + ": flash " + std::to_string(i) + ": "), s);
    if (!f) return f.error();
    s.flashes.push_back(*f);
  }
  return s;
}

Result<MotionScript> loadMotionScript(const std::filesystem::path& path) {
  const auto text = readTextFile(path);
  if (!text) return makeError(path.string() + ": cannot be read");
  return parseMotionScript(*text, path.string());
}

}  // namespace ts::sim
