// Series -> volume: sort along the slice normal, measure spacing, build the
// index->patient transform (docs/SCANS.md "Coordinates").
#include "scans/series_volume.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

#include "core/log.hpp"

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
std::string fileName(const ScanImage& im) { return im.header.path.string(); }

constexpr double kDirectionTolerance = 1e-4;
constexpr double kDuplicateTolerance = 1e-3;  // mm

}  // namespace

std::array<double, 3> SeriesVolume::patientPosition(double i, double j, double k) const {
  const auto& m = indexToPatient;
  return {m[0] * i + m[1] * j + m[2] * k + m[3], m[4] * i + m[5] * j + m[6] * k + m[7],
          m[8] * i + m[9] * j + m[10] * k + m[11]};
}

Result<SeriesVolume> buildSeriesVolume(std::vector<ScanImage> images) {
  if (images.empty()) return makeError("series has no images");
  const ScanImage& first = images.front();
  const std::string& series = first.header.seriesInstanceUid;
  for (const ScanImage& im : images) {
    const ScanHeader& h = im.header;
    if (im.samples != 1) return makeError(fileName(im) + ": colour images cannot form a volume");
    if (h.frames != 1) return makeError(fileName(im) + ": multi-frame images are not assembled into volumes (one slice per file expected)");
    if (!h.geometry.hasPosition || !h.geometry.hasOrientation)
      return makeError(fileName(im) + ": no Image Position/Orientation (Patient): cannot place the slice in a volume");
    if (h.seriesInstanceUid != series)
      return makeError(fileName(im) + ": belongs to another series than " + fileName(first));
    if (h.rows != first.header.rows || h.columns != first.header.columns)
      return makeError("series " + series + " mixes image sizes: " + fileName(first) + " is " + std::to_string(first.header.columns) +
                       "×" + std::to_string(first.header.rows) + ", " + fileName(im) + " is " + std::to_string(h.columns) + "×" +
                       std::to_string(h.rows));
    if (maxDiff(h.geometry.rowDirection, first.header.geometry.rowDirection) > kDirectionTolerance ||
        maxDiff(h.geometry.columnDirection, first.header.geometry.columnDirection) > kDirectionTolerance)
      return makeError("series " + series + " mixes orientations: " + fileName(first) + " has rows " +
                       fmt(first.header.geometry.rowDirection) + " columns " + fmt(first.header.geometry.columnDirection) + ", " +
                       fileName(im) + " has rows " + fmt(h.geometry.rowDirection) + " columns " + fmt(h.geometry.columnDirection));
    if (std::abs(h.geometry.spacingX - first.header.geometry.spacingX) > 1e-4 ||
        std::abs(h.geometry.spacingY - first.header.geometry.spacingY) > 1e-4)
      return makeError("series " + series + " mixes pixel spacings: " + fileName(first) + " and " + fileName(im));
  }
  const std::uint64_t voxelCount = std::uint64_t{first.header.columns} * first.header.rows * images.size();
  if (voxelCount * sizeof(float) > kMaxDecodedBytes)
    return makeError("series " + series + ": volume of " + std::to_string(voxelCount) + " voxels exceeds the 2 GiB limit");

  const Vec3 rowDir = first.header.geometry.rowDirection;
  const Vec3 colDir = first.header.geometry.columnDirection;
  Vec3 n = cross(rowDir, colDir);
  const double nn = norm(n);
  n = {n[0] / nn, n[1] / nn, n[2] / nn};

  // Slice order: position along the normal, never file name or InstanceNumber.
  std::vector<std::size_t> order(images.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::vector<double> d(images.size());
  for (std::size_t i = 0; i < images.size(); ++i) d[i] = dot(images[i].header.geometry.position, n);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d[a] < d[b]; });

  SeriesVolume v;
  v.seriesInstanceUid = series;
  v.modality = first.header.modality;
  v.seriesDescription = first.header.seriesDescription;
  v.columns = first.header.columns;
  v.rows = first.header.rows;
  v.slices = static_cast<unsigned>(images.size());
  v.rowDirection = rowDir;
  v.columnDirection = colDir;
  v.normal = n;
  v.window = first.header.window;
  v.invertedForDisplay = first.header.invertedForDisplay();
  const ScanImage& lowest = images[order.front()];
  v.origin = lowest.header.geometry.position;

  const std::size_t count = images.size();
  double gap = 0.0;
  if (count > 1) {
    double minGap = std::numeric_limits<double>::infinity();
    double maxGap = 0.0;
    for (std::size_t s = 1; s < count; ++s) {
      const double g = d[order[s]] - d[order[s - 1]];
      if (g < kDuplicateTolerance)
        return makeError("series " + series + ": " + fileName(images[order[s - 1]]) + " and " + fileName(images[order[s]]) +
                         " are at the same position along the slice normal (duplicate slices)");
      minGap = std::min(minGap, g);
      maxGap = std::max(maxGap, g);
    }
    gap = (d[order.back()] - d[order.front()]) / static_cast<double>(count - 1);
    const Vec3& pl = images[order.back()].header.geometry.position;
    const Vec3& p0 = lowest.header.geometry.position;
    v.sliceStep = {(pl[0] - p0[0]) / static_cast<double>(count - 1), (pl[1] - p0[1]) / static_cast<double>(count - 1),
                   (pl[2] - p0[2]) / static_cast<double>(count - 1)};
    if (maxGap - minGap > 0.01 * gap + 1e-3) {
      std::ostringstream w;
      w.precision(4);
      w << "series " << series << ": non-uniform slice spacing (gaps " << minGap << " to " << maxGap << " mm; using the mean "
        << gap << " mm)";
      v.warnings.push_back(w.str());
    }
    const double cosTilt = std::clamp(dot(v.sliceStep, n) / norm(v.sliceStep), -1.0, 1.0);
    const double tiltDeg = std::acos(cosTilt) * 180.0 / 3.14159265358979323846;
    if (tiltDeg > 0.05) {
      std::ostringstream w;
      w.precision(3);
      w << "series " << series << ": gantry tilt of " << tiltDeg << "° (slices are offset within their planes; the transform is sheared)";
      v.warnings.push_back(w.str());
    }
  } else {
    gap = first.header.geometry.sliceThickness > 0.0 ? first.header.geometry.sliceThickness : 1.0;
    v.sliceStep = {n[0] * gap, n[1] * gap, n[2] * gap};
  }
  v.spacing = {first.header.geometry.spacingX, first.header.geometry.spacingY, gap};
  const double sx = v.spacing[0];
  const double sy = v.spacing[1];
  v.indexToPatient = {rowDir[0] * sx, colDir[0] * sy, v.sliceStep[0], v.origin[0],
                      rowDir[1] * sx, colDir[1] * sy, v.sliceStep[1], v.origin[1],
                      rowDir[2] * sx, colDir[2] * sy, v.sliceStep[2], v.origin[2],
                      0.0,            0.0,            0.0,             1.0};

  const std::size_t perSlice = static_cast<std::size_t>(v.columns) * v.rows;
  v.voxels.resize(perSlice * count);
  bool anyPadding = false;
  for (const ScanImage& im : images) anyPadding = anyPadding || !im.padding.empty();
  if (anyPadding) v.padding.assign(perSlice * count, 0);
  float lowestReal = std::numeric_limits<float>::infinity();
  for (std::size_t s = 0; s < count; ++s) {
    ScanImage& im = images[order[s]];
    std::copy(im.values.begin(), im.values.end(), v.voxels.begin() + static_cast<std::ptrdiff_t>(s * perSlice));
    for (std::size_t p = 0; p < perSlice; ++p) {
      if (im.isPadding(p)) {
        v.padding[s * perSlice + p] = 1;
      } else {
        lowestReal = std::min(lowestReal, im.values[p]);
      }
    }
    v.sopInstanceUids.push_back(im.header.sopInstanceUid);
    v.files.push_back(im.header.path);
    std::vector<float>().swap(im.values);
  }
  if (anyPadding) {
    v.paddingFill = std::isfinite(lowestReal) ? lowestReal : 0.0f;
    for (std::size_t i = 0; i < v.voxels.size(); ++i)
      if (v.padding[i] != 0) v.voxels[i] = v.paddingFill;
  }
  for (const std::string& w : v.warnings) ts::log::warn(w);
  return v;
}

Result<SeriesVolume> loadSeriesVolume(const std::vector<std::filesystem::path>& files) {
  if (files.empty()) return makeError("no files for the series");
  std::uint64_t bytes = 0;
  std::string series;
  for (const auto& f : files) {
    auto h = readScanHeader(f);
    if (!h) return makeError(h.message());
    if (series.empty()) series = h->seriesInstanceUid;
    if (h->seriesInstanceUid != series)
      return makeError(f.string() + ": belongs to series " + h->seriesInstanceUid + ", not " + series);
    bytes += std::uint64_t{h->rows} * h->columns * h->frames * sizeof(float);
    if (bytes > kMaxDecodedBytes) return makeError("series " + series + ": volume exceeds the 2 GiB limit");
  }
  std::vector<ScanImage> images;
  images.reserve(files.size());
  for (const auto& f : files) {
    auto im = readScanImage(f);
    if (!im) return makeError(im.message());
    images.push_back(std::move(im.value()));
  }
  return buildSeriesVolume(std::move(images));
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
