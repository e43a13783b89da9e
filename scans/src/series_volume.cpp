// Series -> volume: sort along the slice normal, measure spacing, build the
// index->patient transform (docs/SCANS.md "Coordinates").
#include "scans/series_volume.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

#include "core/log.hpp"
#include "gdcm_support.hpp"
#include "scan_image_decode.hpp"

namespace ts::scans {
namespace {

using Vec3 = std::array<double, 3>;
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
double maxDiff(const Vec3& a, const Vec3& b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}
std::string fmt(const Vec3& v) {
  std::ostringstream s;
  s.precision(4);
  s << "[" << v[0] << ", " << v[1] << ", " << v[2] << "]";
  return s.str();
}

constexpr double kDirectionTolerance = 1e-4;
constexpr double kDuplicateTolerance = 1e-3;  // mm

}  // namespace

std::array<double, 3> SeriesVolume::patientPosition(double i, double j, double k) const {
  const auto& m = indexToPatient;
  return {m[0] * i + m[1] * j + m[2] * k + m[3], m[4] * i + m[5] * j + m[6] * k + m[7],
          m[8] * i + m[9] * j + m[10] * k + m[11]};
}

namespace {

std::string fileName(const ScanHeader& h) {
  return h.frameOfFile ? h.path.string() + " frame " + std::to_string(*h.frameOfFile + 1) : h.path.string();
}

// The slices of a series: a single-frame header as it is; an enhanced
// multi-frame header (Enhanced CT/MR) as one view per frame, each with its
// frame's position (Per-frame Functional Groups) and frameOfFile set.
Result<std::vector<ScanHeader>> sliceViews(const std::vector<const ScanHeader*>& headers) {
  std::vector<ScanHeader> views;
  for (const ScanHeader* hp : headers) {
    const ScanHeader& h = *hp;
    if (h.frames == 1) {
      views.push_back(h);
      continue;
    }
    if (h.framePositions.size() != h.frames)
      return makeError(fileName(h) + ": multi-frame image without a position for every frame (Per-frame " +
                       "Functional Groups / Plane Position): cannot place its frames in a volume");
    if (h.frameOrientationsDiffer)
      return makeError(fileName(h) +
                       ": its frames mix orientations (Plane Orientation differs between frames)");
    for (unsigned f = 0; f < h.frames; ++f) {
      ScanHeader v = h;
      v.frames = 1;
      v.frameOfFile = f;
      v.geometry.position = h.framePositions[f];
      v.geometry.hasPosition = true;
      v.framePositions.clear();
      v.frameRescale.clear();
      views.push_back(std::move(v));
    }
  }
  return views;
}

// Validates a series' headers and lays out the volume (everything but the
// voxels): order[s] = index of the header that becomes slice s.
struct SeriesPlan {
  SeriesVolume volume;
  std::vector<std::size_t> order;
};

Result<SeriesPlan> planSeries(const std::vector<const ScanHeader*>& headers) {
  if (headers.empty()) return makeError("series has no images");
  const ScanHeader& first = *headers.front();
  // Quoted in messages: the file's string, made one-line.
  const std::string series = detail::printable(first.seriesInstanceUid);
  for (const ScanHeader* hp : headers) {
    const ScanHeader& h = *hp;
    if (h.isColour()) return makeError(fileName(h) + ": colour images cannot form a volume");
    if (h.frames != 1) return makeError(fileName(h) + ": multi-frame header given as one slice");
    if (!h.geometry.hasPosition || !h.geometry.hasOrientation)
      return makeError(fileName(h) +
                       ": no Image Position/Orientation (Patient): cannot place the slice in a volume");
    if (h.seriesInstanceUid != first.seriesInstanceUid)
      return makeError(fileName(h) + ": belongs to another series than " + fileName(first));
    if (h.rows != first.rows || h.columns != first.columns)
      return makeError("series " + series + " mixes image sizes: " + fileName(first) + " is " +
                       std::to_string(first.columns) + "×" + std::to_string(first.rows) + ", " + fileName(h) +
                       " is " + std::to_string(h.columns) + "×" + std::to_string(h.rows));
    if (maxDiff(h.geometry.rowDirection, first.geometry.rowDirection) > kDirectionTolerance ||
        maxDiff(h.geometry.columnDirection, first.geometry.columnDirection) > kDirectionTolerance)
      return makeError("series " + series + " mixes orientations: " + fileName(first) + " has rows " +
                       fmt(first.geometry.rowDirection) + " columns " + fmt(first.geometry.columnDirection) +
                       ", " + fileName(h) + " has rows " + fmt(h.geometry.rowDirection) + " columns " +
                       fmt(h.geometry.columnDirection));
    if (std::abs(h.geometry.spacingX - first.geometry.spacingX) > 1e-4 ||
        std::abs(h.geometry.spacingY - first.geometry.spacingY) > 1e-4)
      return makeError("series " + series + " mixes pixel spacings: " + fileName(first) + " and " +
                       fileName(h));
  }
  const std::size_t count = headers.size();
  const std::uint64_t voxelCount = std::uint64_t{first.columns} * first.rows * count;
  if (voxelCount * sizeof(float) > kMaxDecodedBytes)
    return makeError("series " + series + ": volume of " + std::to_string(voxelCount) +
                     " voxels exceeds the 2 GiB limit");

  const Vec3 rowDir = first.geometry.rowDirection;
  const Vec3 colDir = first.geometry.columnDirection;
  Vec3 n = cross(rowDir, colDir);
  const double nn = norm(n);
  n = {n[0] / nn, n[1] / nn, n[2] / nn};

  // Slice order: position along the normal, never file name or InstanceNumber.
  SeriesPlan plan;
  plan.order.resize(count);
  std::iota(plan.order.begin(), plan.order.end(), std::size_t{0});
  std::vector<double> d(count);
  for (std::size_t i = 0; i < count; ++i) d[i] = dot(headers[i]->geometry.position, n);
  std::stable_sort(plan.order.begin(), plan.order.end(),
                   [&](std::size_t a, std::size_t b) { return d[a] < d[b]; });
  const auto& order = plan.order;

  SeriesVolume& v = plan.volume;
  v.seriesInstanceUid = first.seriesInstanceUid;
  v.modality = first.modality;
  v.seriesDescription = first.seriesDescription;
  v.columns = first.columns;
  v.rows = first.rows;
  v.slices = static_cast<unsigned>(count);
  v.rowDirection = rowDir;
  v.columnDirection = colDir;
  v.normal = n;
  v.window = first.window;
  v.invertedForDisplay = first.invertedForDisplay();
  const ScanHeader& lowest = *headers[order.front()];
  v.origin = lowest.geometry.position;

  double gap = 0.0;
  if (count > 1) {
    double minGap = std::numeric_limits<double>::infinity();
    double maxGap = 0.0;
    for (std::size_t s = 1; s < count; ++s) {
      const double g = d[order[s]] - d[order[s - 1]];
      if (g < kDuplicateTolerance)
        return makeError("series " + series + ": " + fileName(*headers[order[s - 1]]) + " and " +
                         fileName(*headers[order[s]]) +
                         " are at the same position along the slice normal (duplicate slices)");
      minGap = std::min(minGap, g);
      maxGap = std::max(maxGap, g);
    }
    gap = (d[order.back()] - d[order.front()]) / static_cast<double>(count - 1);
    const Vec3& pl = headers[order.back()]->geometry.position;
    const Vec3& p0 = lowest.geometry.position;
    const auto steps = static_cast<double>(count - 1);
    v.sliceStep = {(pl[0] - p0[0]) / steps, (pl[1] - p0[1]) / steps, (pl[2] - p0[2]) / steps};
    if (maxGap - minGap > 0.01 * gap + 1e-3) {
      std::ostringstream w;
      w.precision(4);
      w << "series " << series << ": non-uniform slice spacing (gaps " << minGap << " to " << maxGap
        << " mm; using the mean " << gap << " mm)";
      v.warnings.push_back(w.str());
    }
    const double cosTilt = std::clamp(dot(v.sliceStep, n) / norm(v.sliceStep), -1.0, 1.0);
    const double tiltDeg = std::acos(cosTilt) * 180.0 / 3.14159265358979323846;
    if (tiltDeg > 0.05) {
      std::ostringstream w;
      w.precision(3);
      w << "series " << series << ": gantry tilt of " << tiltDeg
        << "° (slices are offset within their planes; the transform is sheared)";
      v.warnings.push_back(w.str());
    }
  } else {
    gap = first.geometry.sliceThickness > 0.0 ? first.geometry.sliceThickness : 1.0;
    v.sliceStep = {n[0] * gap, n[1] * gap, n[2] * gap};
  }
  v.spacing = {first.geometry.spacingX, first.geometry.spacingY, gap};
  const double sx = v.spacing[0];
  const double sy = v.spacing[1];
  // clang-format off
  v.indexToPatient = {rowDir[0] * sx, colDir[0] * sy, v.sliceStep[0], v.origin[0],
                      rowDir[1] * sx, colDir[1] * sy, v.sliceStep[1], v.origin[1],
                      rowDir[2] * sx, colDir[2] * sy, v.sliceStep[2], v.origin[2],
                      0.0,            0.0,            0.0,             1.0};
  // clang-format on
  for (std::size_t s = 0; s < count; ++s) {
    v.sopInstanceUids.push_back(headers[order[s]]->sopInstanceUid);
    v.files.push_back(headers[order[s]]->path);
  }
  return plan;
}

// Padding voxels take the smallest real value (so they read as background).
void fillPadding(SeriesVolume& v) {
  if (v.padding.empty()) return;
  float lowestReal = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < v.voxels.size(); ++i)
    if (v.padding[i] == 0) lowestReal = std::min(lowestReal, v.voxels[i]);
  v.paddingFill = std::isfinite(lowestReal) ? lowestReal : 0.0f;
  for (std::size_t i = 0; i < v.voxels.size(); ++i)
    if (v.padding[i] != 0) v.voxels[i] = v.paddingFill;
}

void logWarnings(const SeriesVolume& v) {
  for (const std::string& w : v.warnings) ts::log::warn(w);
}

}  // namespace

Result<SeriesVolume> buildSeriesVolume(std::vector<ScanImage> images) {
  std::vector<const ScanHeader*> headers;
  for (const ScanImage& im : images) {
    if (im.samples != 1) return makeError(im.header.path.string() + ": colour images cannot form a volume");
    headers.push_back(&im.header);
  }
  auto views = sliceViews(headers);
  if (!views) return views.error();
  // Which image and frame each view's pixels come from.
  std::vector<std::pair<std::size_t, std::size_t>> source;
  for (std::size_t i = 0; i < images.size(); ++i)
    for (unsigned f = 0; f < images[i].header.frames; ++f) source.emplace_back(i, f);
  std::vector<const ScanHeader*> ptrs;
  for (const ScanHeader& v : *views) ptrs.push_back(&v);
  auto plan = planSeries(ptrs);
  if (!plan) return plan.error();
  SeriesVolume v = std::move(plan->volume);
  const std::size_t perSlice = static_cast<std::size_t>(v.columns) * v.rows;
  const std::size_t count = ptrs.size();
  v.voxels.resize(perSlice * count);
  bool anyPadding = false;
  for (const ScanImage& im : images) anyPadding = anyPadding || !im.padding.empty();
  if (anyPadding) v.padding.assign(perSlice * count, 0);
  for (std::size_t s = 0; s < count; ++s) {
    const auto [image, frame] = source[plan->order[s]];
    const ScanImage& im = images[image];
    const auto from = static_cast<std::ptrdiff_t>(frame * perSlice);
    std::copy(im.values.begin() + from, im.values.begin() + from + static_cast<std::ptrdiff_t>(perSlice),
              v.voxels.begin() + static_cast<std::ptrdiff_t>(s * perSlice));
    if (!im.padding.empty())
      std::copy(im.padding.begin() + from, im.padding.begin() + from + static_cast<std::ptrdiff_t>(perSlice),
                v.padding.begin() + static_cast<std::ptrdiff_t>(s * perSlice));
  }
  std::vector<ScanImage>().swap(images);
  fillPadding(v);
  logWarnings(v);
  return v;
}

Result<SeriesVolume> loadSeriesVolume(const std::vector<std::filesystem::path>& files) {
  if (files.empty()) return makeError("no files for the series");
  // Pass 1: headers only; sizes and geometry checked before any pixel is decoded.
  std::vector<ScanHeader> headers;
  headers.reserve(files.size());
  std::uint64_t bytes = 0;
  for (const auto& f : files) {
    auto h = readScanHeader(f);
    if (!h) return makeError(h.message());
    if (!headers.empty() && h->seriesInstanceUid != headers.front().seriesInstanceUid)
      return makeError(f.string() + ": belongs to series " + detail::printable(h->seriesInstanceUid) +
                       ", not " + detail::printable(headers.front().seriesInstanceUid));
    bytes += std::uint64_t{h->rows} * h->columns * h->frames * sizeof(float);
    if (bytes > kMaxDecodedBytes)
      return makeError("series " + detail::printable(h->seriesInstanceUid) +
                       ": volume exceeds the 2 GiB limit");
    headers.push_back(std::move(h.value()));
  }
  std::vector<const ScanHeader*> fileHeaders;
  fileHeaders.reserve(headers.size());
  for (const auto& h : headers) fileHeaders.push_back(&h);
  auto views = sliceViews(fileHeaders);
  if (!views) return views.error();
  std::vector<const ScanHeader*> ptrs;
  ptrs.reserve(views->size());
  for (const auto& h : *views) ptrs.push_back(&h);
  auto plan = planSeries(ptrs);
  if (!plan) return plan.error();
  SeriesVolume v = std::move(plan->volume);
  // Pass 2: decode each single-frame slice straight into the volume; a multi-frame
  // file is decoded once and its frames copied to their slices.
  const std::size_t perSlice = static_cast<std::size_t>(v.columns) * v.rows;
  const std::size_t count = ptrs.size();
  v.voxels.resize(perSlice * count);
  const bool mayPad = std::any_of(headers.begin(), headers.end(),
                                  [](const ScanHeader& h) { return h.paddingValue.has_value(); });
  if (mayPad) v.padding.assign(perSlice * count, 0);
  std::filesystem::path decodedPath;
  std::vector<float> decodedValues;
  std::vector<std::uint8_t> decodedPadding;
  for (std::size_t s = 0; s < count; ++s) {
    const ScanHeader& planned = *ptrs[plan->order[s]];
    float* slice = v.voxels.data() + s * perSlice;
    std::uint8_t* slicePad = mayPad ? v.padding.data() + s * perSlice : nullptr;
    if (planned.frameOfFile && decodedPath == planned.path) {
      const std::size_t from = *planned.frameOfFile * perSlice;
      std::copy_n(decodedValues.begin() + static_cast<std::ptrdiff_t>(from), perSlice, slice);
      if (slicePad)
        std::copy_n(decodedPadding.begin() + static_cast<std::ptrdiff_t>(from), perSlice, slicePad);
      continue;
    }
    auto opened = detail::openImage(planned.path);
    if (!opened) return opened.error();
    const unsigned expectFrames = planned.frameOfFile ? opened->header.frames : 1u;
    if (opened->header.rows != planned.rows || opened->header.columns != planned.columns ||
        opened->header.frames != expectFrames ||
        (planned.frameOfFile && *planned.frameOfFile >= expectFrames) || opened->outputSamples() != 1 ||
        opened->header.seriesInstanceUid != planned.seriesInstanceUid)
      return makeError(planned.path.string() + ": changed while the series was being read");
    detail::DecodeInfo info;
    if (!planned.frameOfFile) {
      if (auto st = detail::decodeInto(*opened, slice, slicePad, info); !st) return st.error();
      continue;
    }
    decodedPath = planned.path;
    decodedValues.assign(perSlice * expectFrames, 0.0f);
    decodedPadding.assign(mayPad ? perSlice * expectFrames : 0, 0);
    if (auto st =
            detail::decodeInto(*opened, decodedValues.data(), mayPad ? decodedPadding.data() : nullptr, info);
        !st)
      return st.error();
    const std::size_t from = *planned.frameOfFile * perSlice;
    std::copy_n(decodedValues.begin() + static_cast<std::ptrdiff_t>(from), perSlice, slice);
    if (slicePad) std::copy_n(decodedPadding.begin() + static_cast<std::ptrdiff_t>(from), perSlice, slicePad);
  }
  fillPadding(v);
  logWarnings(v);
  return v;
}

Volume16 toUint16(const SeriesVolume& volume) {
  Volume16 out;
  if (volume.voxels.empty()) return out;
  const auto [lo, hi] = std::minmax_element(volume.voxels.begin(), volume.voxels.end());
  const double vmin = *lo;
  const double vmax = *hi;
  bool integral = true;
  for (float x : volume.voxels) {
    if (x != std::floor(x)) {
      integral = false;
      break;
    }
  }
  out.intercept = vmin;
  out.exact = integral && vmax - vmin <= 65535.0;
  out.slope = out.exact ? 1.0 : std::max(vmax - vmin, 1e-30) / 65535.0;
  out.voxels.resize(volume.voxels.size());
  for (std::size_t i = 0; i < volume.voxels.size(); ++i) {
    const double u = std::round((volume.voxels[i] - vmin) / out.slope);
    out.voxels[i] = static_cast<std::uint16_t>(std::clamp(u, 0.0, 65535.0));
  }
  return out;
}

ValueStats computeStats(const SeriesVolume& volume) {
  ValueStats s;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  double sum = 0.0;
  for (std::size_t i = 0; i < volume.voxels.size(); ++i) {
    if (!volume.padding.empty() && volume.padding[i] != 0) continue;
    const double v = volume.voxels[i];
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    sum += v;
    ++s.count;
  }
  if (s.count > 0) {
    s.min = lo;
    s.max = hi;
    s.mean = sum / static_cast<double>(s.count);
  }
  return s;
}

}  // namespace ts::scans
