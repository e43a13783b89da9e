#include "core/text_file.hpp"
#include "app/sim/motion_script.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include <Eigen/Geometry>

#include "app/toml_document.hpp"

namespace ts::sim {

int MotionScript::frameCount() const { return std::max(1, static_cast<int>(std::lround(durationS * fps))); }

Keyframe poseAt(const ToolTrack& track, double t) {
  const auto& k = track.keyframes;
  if (k.empty()) return {};
  if (t <= k.front().t) return k.front();
  if (t >= k.back().t) return k.back();
  const auto hi = std::upper_bound(k.begin(), k.end(), t, [](double x, const Keyframe& f) { return x < f.t; });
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

// Where a key lives, for messages: "script.toml: tool 0 'grasper': keyframe 2: tip: ...".
struct Where {
  std::string prefix;
  Error err(const std::string& key, const std::string& why) const { return makeError(prefix + key + ": " + why); }
};

Status unknownKeys(const toml::table& t, const std::set<std::string>& known, const Where& w) {
  for (auto&& [k, v] : t) {
    (void)v;
    if (!known.count(std::string(k.str()))) return w.err(std::string(k.str()), "unknown key");
  }
  return {};
}

Result<double> number(const toml::table& t, const std::string& key, const Where& w, double lo, double hi,
                      std::optional<double> fallback = std::nullopt) {
  const toml::node* n = t.get(key);
  if (!n) {
    if (fallback) return *fallback;
    return w.err(key, "missing");
  }
  if (!n->is_number()) return w.err(key, "expected a number");
  const double v = *n->value<double>();
  if (!(v >= lo && v <= hi)) {
    std::ostringstream os;
    os << "value " << v << " out of range [" << lo << ", " << hi << "]";
    return w.err(key, os.str());
  }
  return v;
}

Result<bool> boolean(const toml::table& t, const std::string& key, const Where& w, bool fallback) {
  const toml::node* n = t.get(key);
  if (!n) return fallback;
  if (!n->is_boolean()) return w.err(key, "expected true or false");
  return *n->value<bool>();
}

Result<Eigen::Vector3d> vec3(const toml::table& t, const std::string& key, const Where& w) {
  const toml::node* n = t.get(key);
  if (!n) return w.err(key, "missing");
  const toml::array* a = n->as_array();
  if (!a) return w.err(key, "expected an array of 3 numbers");
  if (a->size() != 3) return w.err(key, "expected 3 numbers, got " + std::to_string(a->size()));
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    const toml::node* e = a->get(static_cast<std::size_t>(i));
    if (!e->is_number()) return w.err(key, "element " + std::to_string(i) + " is not a number");
    v[i] = *e->value<double>();
    if (!std::isfinite(v[i])) return w.err(key, "element " + std::to_string(i) + " is not finite");
  }
  return v;
}

Result<SceneOptions> parseScene(const toml::table& t, const Where& w) {
  static const std::set<std::string> known{
      "noise_sigma",    "vignetting",    "fov_radius",         "motion_blur",
      "shutter",        "supersample",   "distortion",         "tissue",
      "jaws",           "auto_exposure", "light_reference_mm", "tissue_exposure_mm",
      "ambient",        "specular",      "shininess",          "seed",
      "breathing_mm",   "breathing_hz",  "vein_rgb",           "vein_strength",
      "subpixel_passes"};
  if (auto st = unknownKeys(t, known, w); !st) return st.error();
  SceneOptions o;
#define TS_NUM(field, key, lo, hi)                                      \
  {                                                                     \
    auto v = number(t, key, w, lo, hi, static_cast<double>(o.field));   \
    if (!v) return v.error();                                           \
    o.field = static_cast<decltype(o.field)>(*v);                       \
  }
#define TS_BOOL(field, key)                  \
  {                                          \
    auto v = boolean(t, key, w, o.field);    \
    if (!v) return v.error();                \
    o.field = *v;                            \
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
    auto v = vec3(t, "vein_rgb", w);
    if (!v) return v.error();
    if (v->minCoeff() < 0.0 || v->maxCoeff() > 1.0) return w.err("vein_rgb", "values must lie in [0, 1]");
    o.veinRgb = *v;
  }
  for (const char* key : {"motion_blur", "supersample", "subpixel_passes", "seed"}) {
    const toml::node* n = t.get(key);
    if (!n) continue;
    if (!n->is_integer()) return w.err(key, "expected an integer");
    const std::int64_t v = *n->value<std::int64_t>();
    const std::string k = key;
    if (k == "motion_blur") {
      if (v < 1 || v > 32) return w.err(k, "value " + std::to_string(v) + " out of range [1, 32]");
      o.motionBlur = static_cast<int>(v);
    } else if (k == "supersample") {
      if (v < 1 || v > 4) return w.err(k, "value " + std::to_string(v) + " out of range [1, 4]");
      o.supersample = static_cast<int>(v);
    } else if (k == "subpixel_passes") {
      if (!isSubpixelPassCount(v)) return w.err(k, "value " + std::to_string(v) + " is not 1, 2, 4 or 8");
      o.subpixelPasses = static_cast<int>(v);
    } else {
      if (v < 0 || v > 0xffffffffLL) return w.err(k, "value " + std::to_string(v) + " out of range [0, 4294967295]");
      o.seed = static_cast<std::uint32_t>(v);
    }
  }
  return o;
}

Result<Keyframe> parseKeyframe(const toml::table& t, const Where& w) {
  static const std::set<std::string> known{"t", "tip", "entry", "jaw_deg", "switch"};
  if (auto st = unknownKeys(t, known, w); !st) return st.error();
  Keyframe k;
  auto time = number(t, "t", w, 0.0, 1e6);
  if (!time) return time.error();
  k.t = *time;
  auto tip = vec3(t, "tip", w);
  if (!tip) return tip.error();
  k.tip = *tip;
  auto entry = vec3(t, "entry", w);
  if (!entry) return entry.error();
  k.entry = *entry;
  if ((k.entry - k.tip).norm() < 1.0) return w.err("entry", "must be at least 1 mm from tip");
  auto jaw = number(t, "jaw_deg", w, 0.0, 120.0);
  if (!jaw) return jaw.error();
  k.jawDeg = *jaw;
  const toml::node* s = t.get("switch");
  if (!s) return w.err("switch", "missing");
  const toml::array* a = s->as_array();
  if (!a || a->size() != 2) return w.err("switch", "expected an array of 2 booleans");
  for (std::size_t i = 0; i < 2; ++i) {
    if (!a->get(i)->is_boolean()) return w.err("switch", "element " + std::to_string(i) + " is not a boolean");
    k.switches[i] = *a->get(i)->value<bool>();
  }
  return k;
}

// The tables of an optional array of tables `[[key]]` (none when absent).
Result<std::vector<const toml::table*>> tableArray(const toml::table& root, const std::string& key,
                                                   const Where& w) {
  std::vector<const toml::table*> out;
  const toml::node* n = root.get(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) return w.err(key, "expected [[" + key + "]] tables");
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::table* t = a->get(i)->as_table();
    if (!t) return makeError(w.prefix + key + " " + std::to_string(i) + ": expected a table");
    out.push_back(t);
  }
  return out;
}

Result<Eigen::Vector3d> direction(const toml::table& t, const std::string& key, const Where& w,
                                  const Eigen::Vector3d& fallback, bool zeroAllowed) {
  if (!t.get(key)) return fallback;
  auto v = vec3(t, key, w);
  if (!v) return v.error();
  if (!zeroAllowed && v->norm() < 1e-9) return w.err(key, "must not be the zero vector");
  return *v;
}

Result<Prop> parseProp(const toml::table& t, const Where& w) {
  static const std::set<std::string> known{"shape", "centre", "axis", "x_axis", "size", "rgb"};
  if (auto st = unknownKeys(t, known, w); !st) return st.error();
  Prop p;
  const toml::node* shape = t.get("shape");
  if (!shape) return w.err("shape", "missing");
  const std::string name = shape->value<std::string>().value_or("");
  if (name == "cylinder")
    p.shape = Prop::Shape::Cylinder;
  else if (name == "box")
    p.shape = Prop::Shape::Box;
  else if (name == "disc")
    p.shape = Prop::Shape::Disc;
  else
    return w.err("shape", "expected \"cylinder\", \"box\" or \"disc\"");
  auto centre = vec3(t, "centre", w);
  if (!centre) return centre.error();
  p.centre = *centre;
  auto axis = direction(t, "axis", w, p.axis, false);
  if (!axis) return axis.error();
  p.axis = axis->normalized();
  auto xAxis = direction(t, "x_axis", w, p.xAxis, true);
  if (!xAxis) return xAxis.error();
  if (xAxis->norm() > 1e-9 && xAxis->normalized().cross(p.axis).norm() < 1e-6)
    return w.err("x_axis", "must not be parallel to axis");
  p.xAxis = *xAxis;
  auto size = vec3(t, "size", w);
  if (!size) return size.error();
  // The extents the shape uses must be positive (a box may be flat: z = 0).
  const bool ok = p.shape == Prop::Shape::Box    ? size->x() > 0 && size->y() > 0 && size->z() >= 0
                  : p.shape == Prop::Shape::Disc ? size->x() > 0
                                                 : size->x() > 0 && size->z() > 0;
  if (!ok || size->minCoeff() < 0)
    return w.err("size", p.shape == Prop::Shape::Box ? "box: x, y must be > 0 and z >= 0 (mm)"
                         : p.shape == Prop::Shape::Disc
                             ? "disc: the diameter (first element) must be > 0 (mm)"
                             : "cylinder: diameter and length (first, third) must be > 0 (mm)");
  p.size = *size;
  if (t.get("rgb")) {
    auto rgb = vec3(t, "rgb", w);
    if (!rgb) return rgb.error();
    if (rgb->minCoeff() < 0.0 || rgb->maxCoeff() > 1.0) return w.err("rgb", "values must lie in [0, 1]");
    p.rgb = *rgb;
  }
  return p;
}

Result<Flash> parseFlash(const toml::table& t, const Where& w, const MotionScript& s) {
  static const std::set<std::string> known{"tool", "frame", "radius_breadths", "offset_breadths", "peak"};
  if (auto st = unknownKeys(t, known, w); !st) return st.error();
  Flash f;
  const toml::node* tool = t.get("tool");
  if (!tool) return w.err("tool", "missing");
  if (!tool->is_string()) return w.err("tool", "expected a string");
  f.tool = *tool->value<std::string>();
  if (std::none_of(s.tools.begin(), s.tools.end(), [&](const ToolTrack& k) { return k.name == f.tool; }))
    return w.err("tool", quote(f.tool) + " is not a [[tool]] of the script");
  const toml::node* frame = t.get("frame");
  if (!frame) return w.err("frame", "missing");
  if (!frame->is_integer()) return w.err("frame", "expected an integer");
  const std::int64_t i = *frame->value<std::int64_t>();
  if (i < 0 || i >= s.frameCount())
    return w.err("frame", "value " + std::to_string(i) + " out of range [0, " +
                              std::to_string(s.frameCount() - 1) + "]");
  f.frame = static_cast<int>(i);
  auto radius = number(t, "radius_breadths", w, 0.01, 10.0, f.radiusBreadths);
  if (!radius) return radius.error();
  f.radiusBreadths = *radius;
  auto offset = number(t, "offset_breadths", w, -10.0, 10.0, f.offsetBreadths);
  if (!offset) return offset.error();
  f.offsetBreadths = *offset;
  auto peak = number(t, "peak", w, 0.0, 1e5, f.peak);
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
  const toml::node* nameNode = tt->get("name");
  if (!nameNode) return makeError(toolWhere + ": name: missing");
  if (!nameNode->is_string() || nameNode->value<std::string>()->empty())
    return makeError(toolWhere + ": name: expected a non-empty string");
  track.name = *nameNode->value<std::string>();
  const Where tw{toolWhere + " " + quote(track.name) + ": "};
  if (!names.insert(track.name).second) return tw.err("name", "duplicate tool");
  if (auto st = unknownKeys(*tt, {"name", "keyframes"}, tw); !st) return st.error();
  const toml::node* kn = tt->get("keyframes");
  if (!kn) return tw.err("keyframes", "missing");
  const toml::array* ka = kn->as_array();
  if (!ka || ka->empty()) return tw.err("keyframes", "expected a non-empty array of tables");
  for (std::size_t j = 0; j < ka->size(); ++j) {
    const Where kw{tw.prefix + "keyframe " + std::to_string(j) + ": "};
    const toml::table* kt = ka->get(j)->as_table();
    if (!kt) return makeError(kw.prefix + "expected a table { t = ..., tip = [...], ... }");
    auto k = parseKeyframe(*kt, kw);
    if (!k) return k.error();
    if (!track.keyframes.empty() && !(k->t > track.keyframes.back().t)) {
      std::ostringstream os;
      os << "must increase (" << k->t << " after " << track.keyframes.back().t << ")";
      return kw.err("t", os.str());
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
  const Where top{sourceName + ": "};
  static const std::set<std::string> known{"duration_s", "fps",   "width", "height",
                                           "tool",       "scene", "prop",  "flash"};
  if (auto st = unknownKeys(root, known, top); !st) return st.error();
  MotionScript s;
  s.source = sourceName;
  auto dur = number(root, "duration_s", top, 1e-3, 3600.0);
  if (!dur) return dur.error();
  s.durationS = *dur;
  auto fps = number(root, "fps", top, 1.0, 1000.0);
  if (!fps) return fps.error();
  s.fps = *fps;
  for (const char* key : {"width", "height"}) {
    const toml::node* n = root.get(key);
    if (!n) return top.err(key, "missing");
    if (!n->is_integer()) return top.err(key, "expected an integer");
    const std::int64_t v = *n->value<std::int64_t>();
    if (v < 16 || v > 8192) return top.err(key, "value " + std::to_string(v) + " out of range [16, 8192]");
    (std::string(key) == "width" ? s.width : s.height) = static_cast<int>(v);
  }
  if (const toml::node* sc = root.get("scene")) {
    const toml::table* t = sc->as_table();
    if (!t) return top.err("scene", "expected a table");
    auto o = parseScene(*t, Where{sourceName + ": scene: "});
    if (!o) return o.error();
    s.scene = *o;
  }
  auto props = tableArray(root, "prop", top);
  if (!props) return props.error();
  for (std::size_t i = 0; i < props->size(); ++i) {
    auto p = parseProp(*(*props)[i], Where{sourceName + ": prop " + std::to_string(i) + ": "});
    if (!p) return p.error();
    s.props.push_back(*p);
  }
  // A static scene (props only, e.g. a calibration board) needs no tool.
  const toml::node* toolsNode = root.get("tool");
  if (!toolsNode && s.props.empty()) return top.err("tool", "missing (no [[tool]] entries)");
  if (toolsNode) {
    const toml::array* tools = toolsNode->as_array();
    if (!tools || tools->empty()) return top.err("tool", "expected [[tool]] entries");
    std::set<std::string> names;
    for (std::size_t i = 0; i < tools->size(); ++i) {
      auto track = parseToolTrack(tools->get(i)->as_table(), i, sourceName, names);
      if (!track) return track.error();
      s.tools.push_back(std::move(track).value());
    }
  }
  auto flashes = tableArray(root, "flash", top);
  if (!flashes) return flashes.error();
  for (std::size_t i = 0; i < flashes->size(); ++i) {
    auto f = parseFlash(*(*flashes)[i], Where{sourceName + ": flash " + std::to_string(i) + ": "}, s);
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
