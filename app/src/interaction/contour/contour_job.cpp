#include "app/interaction/contour_job.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>

#include "app/interaction/closed_spline.hpp"
#include "app/interaction/snake_refinement.hpp"
#include "core/text_file.hpp"

namespace ts::interaction {

namespace {

constexpr int kMinSeeds = 3;
constexpr std::size_t kMin3dSamples = 256;  // the 3D curve's samples, at least

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::optional<double> number(std::string_view s) {
  s = trim(s);
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(
        line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

Result<cv::Mat> readSizedImage(const std::filesystem::path& path, int flags, cv::Size size) {
  cv::Mat m = cv::imread(path.string(), flags);
  if (m.empty()) return makeError(path.string() + ": cannot read the image");
  if (m.size() != size)
    return makeError(path.string() + ": image is " + std::to_string(m.cols) + "x" + std::to_string(m.rows) +
                     ", --size says " + std::to_string(size.width) + "x" + std::to_string(size.height));
  return m;
}

}  // namespace

Result<cv::Size> parseImageSize(std::string_view text) {
  const std::size_t x = text.find('x');
  const auto bad = [&] { return makeError("--size: '" + std::string(text) + "' is not WxH (e.g. 640x480)"); };
  if (x == std::string_view::npos) return bad();
  int w = 0, h = 0;
  const std::string_view ws = text.substr(0, x), hs = text.substr(x + 1);
  if (std::from_chars(ws.data(), ws.data() + ws.size(), w).ptr != ws.data() + ws.size() || ws.empty())
    return bad();
  if (std::from_chars(hs.data(), hs.data() + hs.size(), h).ptr != hs.data() + hs.size() || hs.empty())
    return bad();
  if (w <= 0 || h <= 0) return bad();
  return cv::Size(w, h);
}

Result<SeedTable> parseSeedsCsv(std::string_view text, const std::string& name, cv::Size size) {
  SeedTable t;
  std::vector<int> lineOf;
  std::size_t columns = 0;
  int lineNo = 0;
  bool header = true;
  for (std::size_t start = 0; start <= text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = trim(text.substr(start, end - start));
    start = end + 1;
    ++lineNo;
    if (line.empty()) continue;
    if (header) {  // the header's names are free
      header = false;
      continue;
    }
    const std::string at = name + ": line " + std::to_string(lineNo) + ": ";
    const std::vector<std::string_view> fields = split(line);
    if (fields.size() != 2 && fields.size() != 5)
      return makeError(at + std::to_string(fields.size()) + " fields; expected u,v or u,v,x,y,z");
    if (columns != 0 && fields.size() != columns)
      return makeError(at + std::to_string(fields.size()) + " fields, earlier rows have " +
                       std::to_string(columns));
    columns = fields.size();
    double v[5] = {};
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const auto value = number(fields[i]);
      if (!value)
        return makeError(at + "field " + std::to_string(i + 1) + " '" + std::string(trim(fields[i])) +
                         "' is not a number");
      v[i] = *value;
    }
    // Pixel centres run from 0 to W−1; the image covers [−0.5, W − 0.5).
    if (v[0] < -0.5 || v[0] >= size.width - 0.5 || v[1] < -0.5 || v[1] >= size.height - 0.5)
      return makeError(at + "seed (" + fmt(v[0]) + ", " + fmt(v[1]) + ") is outside the " +
                       std::to_string(size.width) + "x" + std::to_string(size.height) + " image");
    t.px.emplace_back(v[0], v[1]);
    if (columns == 5) t.mm.emplace_back(v[2], v[3], v[4]);
    lineOf.push_back(lineNo);
  }
  if (t.px.size() < kMinSeeds)
    return makeError(name + ": " + std::to_string(t.px.size()) + " seeds; a contour needs at least " +
                     std::to_string(kMinSeeds));
  for (std::size_t i = 0; i < t.px.size(); ++i) {
    const std::size_t j = (i + 1) % t.px.size();
    if (t.px[i] == t.px[j])
      return makeError(name + ": lines " + std::to_string(lineOf[i]) + " and " + std::to_string(lineOf[j]) +
                       ": the same seed (" + fmt(t.px[i].x()) + ", " + fmt(t.px[i].y()) + ") twice in a row" +
                       (j == 0 ? " (the last joins the first)" : ""));
  }
  return t;
}

Result<ContourJobResult> runContourJob(const ContourJobOptions& o) {
  auto size = parseImageSize(o.size);
  if (!size) return size.error();
  if (!o.refine.empty() && o.refine != "snake")
    return makeError("--refine: unknown method '" + o.refine + "' (known: snake)");
  if (!o.refine.empty() && o.image.empty()) return makeError("--refine: needs --image");
  const auto text = readTextFile(o.seeds);
  if (!text) return makeError(o.seeds.string() + ": cannot read");
  auto table = parseSeedsCsv(*text, o.seeds.string(), *size);
  if (!table) return table.error();
  cv::Mat frame, truth;
  if (!o.image.empty()) {
    auto m = readSizedImage(o.image, cv::IMREAD_COLOR, *size);
    if (!m) return m.error();
    frame = *m;
  }
  if (!o.truth.empty()) {
    auto m = readSizedImage(o.truth, cv::IMREAD_GRAYSCALE, *size);
    if (!m) return m.error();
    truth = *m;
  }

  ContourJobResult r;
  r.seeds = table->px.size();
  if (o.polygon) {
    r.contourPx = sampleClosedPolygon(table->px, o.spacingPx);
  } else {
    const auto spline = ClosedSpline2::fit(table->px);
    if (!spline) return makeError(o.seeds.string() + ": " + spline.message());
    r.contourPx = spline->sampleBySpacing(o.spacingPx);
  }
  if (o.refine == "snake") {
    const auto refined = refineSeedContour(frame, r.contourPx, table->px, o.snake, o.spacingPx);
    if (!refined) return makeError(o.image.string() + ": " + refined.message());
    r.contourPx = refined->contour;
    r.refined = true;
  }
  r.mask = rasterizeContour(r.contourPx, *size);
  r.areaPx = cv::countNonZero(r.mask);
  r.polygonAreaPx = polygonArea(r.contourPx);
  if (!table->mm.empty()) {
    Polyline3 curve;
    if (o.polygon) {
      curve = table->mm;
    } else if (const auto s3 = ClosedSpline3::fit(table->mm)) {
      curve = s3->sample(std::max<std::size_t>(r.contourPx.size(), kMin3dSamples));
    } else {
      return makeError(o.seeds.string() + ": 3D seeds: " + s3.message());
    }
    r.areaMm2 = planarArea(curve, table->mm);
  }
  if (!truth.empty()) r.truth = compareRegions(r.mask, truth);
  return r;
}

nlohmann::ordered_json contourJson(const ContourJobResult& r) {
  const auto round = [](double v, double step) { return std::round(v / step) * step; };
  nlohmann::ordered_json j;
  j["seeds"] = r.seeds;
  j["area_px"] = r.areaPx;
  // Refined, the mm² belongs to the seeds' curve, not to the refined one (no camera to lift it): named so.
  if (r.areaMm2) j[r.refined ? "seed_curve_area_mm2" : "area_mm2"] = round(*r.areaMm2, 0.01);
  j["area_polygon_px"] = round(r.polygonAreaPx, 0.1);
  if (r.truth) {
    j["truth_area_px"] = r.truth->truthAreaPx;
    j["area_error_pct"] = round(r.truth->areaErrorPct, 0.001);
    j["iou"] = round(r.truth->iou, 0.0001);
    j["dice"] = round(r.truth->dice, 0.0001);
    j["mean_distance_px"] = round(r.truth->meanDistancePx, 0.001);
    j["hausdorff_px"] = round(r.truth->hausdorffPx, 0.001);
  }
  return j;
}

std::string contourText(const ContourJobResult& r) {
  std::string out;
  const nlohmann::ordered_json j = contourJson(r);
  for (auto it = j.begin(); it != j.end(); ++it) out += it.key() + ": " + it.value().dump() + "\n";
  return out;
}

Result<std::vector<unsigned char>> encodeMaskPng(const cv::Mat& mask) {
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", mask, bytes)) return makeError("cannot encode the mask as PNG");
  return bytes;
}

}  // namespace ts::interaction
