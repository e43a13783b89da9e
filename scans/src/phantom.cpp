// The demo patient (see phantom.hpp). All geometry in LPS mm: +x patient
// left, +y posterior, +z superior; the patient lies supine, head first.
#include "scans/phantom.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <system_error>

#include "scans/dicom_writer.hpp"

namespace ts::scans::phantom {
namespace {

double sq(double v) { return v * v; }

// Squared normalised radius of an axis-aligned ellipsoid.
double ellipsoid(double x, double y, double z, double cx, double cy, double cz, double a, double b,
                 double c) {
  return sq((x - cx) / a) + sq((y - cy) / b) + sq((z - cz) / c);
}

// Distance from p to the segment a-b.
double segmentDistance(double x, double y, double z, const double* a, const double* b) {
  const double abx = b[0] - a[0], aby = b[1] - a[1], abz = b[2] - a[2];
  const double t = std::clamp(
      ((x - a[0]) * abx + (y - a[1]) * aby + (z - a[2]) * abz) / (abx * abx + aby * aby + abz * abz), 0.0,
      1.0);
  return std::sqrt(sq(x - a[0] - t * abx) + sq(y - a[1] - t * aby) + sq(z - a[2] - t * abz));
}

struct Tube {
  double a[3];
  double b[3];
  double radius;
  Tissue tissue;
};

// Renal and hepatic vessels.
constexpr Tube kTubes[] = {
    {{14, 28, -100}, {-60, 48, -106}, 3.0, Tissue::Aorta},        // right renal artery
    {{14, 28, -96}, {60, 48, -98}, 3.0, Tissue::Aorta},           // left renal artery
    {{-20, 26, -92}, {-58, 46, -100}, 4.0, Tissue::Ivc},          // right renal vein
    {{-20, 26, -90}, {60, 46, -94}, 4.0, Tissue::Ivc},            // left renal vein
    {{-15, 15, -85}, {-65, -5, -25}, 6.0, Tissue::PortalVein},    // portal vein into the liver
    {{-45, 5, -50}, {-20, -30, -20}, 4.0, Tissue::PortalVein},    // left portal branch
    {{-80, 10, -20}, {-25, 25, -8}, 5.0, Tissue::HepaticVein},    // right hepatic vein to the IVC
    {{-55, -35, -30}, {-22, 20, -10}, 4.0, Tissue::HepaticVein},  // middle hepatic vein
};

// Deterministic noise: hash of the voxel index -> approx. N(0, 1).
double noise(std::uint32_t i, std::uint32_t j, std::uint32_t k, std::uint32_t seed) {
  double sum = 0.0;
  for (std::uint32_t n = 0; n < 4; ++n) {
    std::uint32_t h = i * 73856093u ^ j * 19349663u ^ k * 83492791u ^ (seed + n) * 2654435761u;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    sum += static_cast<double>(h) / 4294967296.0 - 0.5;
  }
  return sum * 1.7320508075688772;  // 4 uniforms: variance 1/3 -> scale to 1
}

std::string uid(const std::string& suffix) { return std::string(kUidRoot) + "." + suffix; }
const std::string kFrameOfReference = uid("9.1");

ScanHeader baseHeader(const std::string& modality, const std::string& sopClass) {
  ScanHeader h;
  h.modality = modality;
  h.sopClassUid = sopClass;
  h.transferSyntaxUid = "1.2.840.10008.1.2.1";
  h.samplesPerPixel = 1;
  h.bitsAllocated = 16;
  h.bitsStored = 12;
  h.highBit = 11;
  h.pixelSigned = false;
  h.photometric = "MONOCHROME2";
  h.frames = 1;
  return h;
}

using Sampler = double (*)(Tissue);

// The sampling grid of an axial series: size × size pixels of pixelMm centred
// on the torso, `slices` slices sliceMm apart from zFirstMm (slice centres).
struct AxialGrid {
  unsigned size;
  unsigned slices;
  double pixelMm;
  double sliceMm;
  double zFirstMm;
};

// Axial slices sampled on `grid`; the file order is independent of the slice
// order (set by the caller through InstanceNumber).
std::vector<ScanImage> axialSeries(const ScanHeader& proto, const AxialGrid& grid, Sampler value,
                                   double noiseSigma, std::uint32_t seed, bool padOutsideCircle,
                                   double minValue, double maxValue) {
  const unsigned size = grid.size, slices = grid.slices;
  const double spacing = grid.pixelMm;
  std::vector<ScanImage> out;
  out.reserve(slices);
  const double x0 = -spacing * (size - 1) / 2.0;
  const double y0 = x0;
  const double circle = sq(190.0);
  for (unsigned k = 0; k < slices; ++k) {
    ScanImage im;
    im.header = proto;
    im.header.rows = size;
    im.header.columns = size;
    PlaneGeometry& g = im.header.geometry;
    g.hasPosition = g.hasOrientation = g.hasSpacing = true;
    const double z = grid.zFirstMm + grid.sliceMm * k;
    g.position = {x0, y0, z};
    g.rowDirection = {1, 0, 0};
    g.columnDirection = {0, 1, 0};
    g.spacingX = g.spacingY = spacing;
    g.sliceThickness = grid.sliceMm;
    im.samples = 1;
    im.sampleBits = proto.bitsStored;
    im.values.resize(static_cast<std::size_t>(size) * size);
    if (padOutsideCircle) im.padding.assign(im.values.size(), 0);
    for (unsigned j = 0; j < size; ++j) {
      const double y = y0 + spacing * j;
      for (unsigned i = 0; i < size; ++i) {
        const double x = x0 + spacing * i;
        const std::size_t idx = static_cast<std::size_t>(j) * size + i;
        if (padOutsideCircle && x * x + y * y > circle) {
          im.padding[idx] = 1;
          im.values[idx] = static_cast<float>(minValue);
          continue;
        }
        const Tissue t = tissueAt(x, y, z);
        double v = value(t);
        if (t != Tissue::Air) v += noiseSigma * noise(i, j, k, seed);
        if (t == Tissue::Air && !padOutsideCircle)
          v = std::abs(noiseSigma * noise(i, j, k, seed));  // MR: Rician-like floor
        im.values[idx] = static_cast<float>(std::clamp(std::round(v), minValue, maxValue));
      }
    }
    out.push_back(std::move(im));
  }
  return out;
}

double attenuation(Tissue t) {
  return std::max(0.0, 0.0195 * (1.0 + ctHu(t) / 1000.0));
}  // mm^-1 near 70 keV

struct Projection {
  unsigned columns, rows;
  double spacing;
  bool lateral;  // ray along x (else along y)
};

// Line integrals of attenuation through the torso (parallel beam).
std::vector<double> project(const Projection& p) {
  std::vector<double> out(static_cast<std::size_t>(p.columns) * p.rows);
  const double step = 2.5;
  const double zTop = 60.0;
  const double u0 = -p.spacing * (p.columns - 1) / 2.0;
  for (unsigned r = 0; r < p.rows; ++r) {
    const double z = zTop - p.spacing * r;
    for (unsigned c = 0; c < p.columns; ++c) {
      const double u = u0 + p.spacing * c;
      double sum = 0.0;
      for (double s = -180.0; s <= 180.0; s += step) {
        const Tissue t = p.lateral ? tissueAt(s, u, z) : tissueAt(u, s, z);
        if (t != Tissue::Air) sum += attenuation(t) * step;
      }
      out[static_cast<std::size_t>(r) * p.columns + c] = sum;
    }
  }
  return out;
}

ScanImage dxImage(const Projection& p, const std::vector<double>& line, double gain, unsigned bits,
                  bool monochrome1) {
  ScanImage im;
  im.header = baseHeader("DX", "1.2.840.10008.5.1.4.1.1.1.1");
  im.header.bitsAllocated = bits <= 8 ? 8 : 16;
  im.header.bitsStored = bits;
  im.header.highBit = bits - 1;
  im.header.rows = p.rows;
  im.header.columns = p.columns;
  im.header.photometric = monochrome1 ? "MONOCHROME1" : "MONOCHROME2";
  im.header.geometry.hasSpacing = true;
  im.header.geometry.spacingX = im.header.geometry.spacingY = p.spacing;
  im.samples = 1;
  im.sampleBits = bits;
  const double top = std::ldexp(1.0, static_cast<int>(bits)) - 1.0;
  im.values.resize(line.size());
  double lo = top, hi = 0.0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const double v = std::clamp(std::round(line[i] * gain), 0.0, top);
    im.values[i] = static_cast<float>(monochrome1 ? top - v : v);
    lo = std::min(lo, static_cast<double>(im.values[i]));
    hi = std::max(hi, static_cast<double>(im.values[i]));
  }
  if (bits > 8) im.header.window = Window{std::round((lo + hi) / 2.0), std::max(1.0, hi - lo)};
  return im;
}

void setStudy(ScanHeader& h, const std::string& study, const std::string& series, const std::string& date,
              const std::string& time, const std::string& studyDescription,
              const std::string& seriesDescription, int seriesNumber) {
  h.studyInstanceUid = uid(study);
  h.seriesInstanceUid = uid(series);
  h.studyDate = h.seriesDate = h.contentDate = date;
  h.studyTime = h.seriesTime = time;
  h.studyDescription = studyDescription;
  h.seriesDescription = seriesDescription;
  h.seriesNumber = seriesNumber;
}

}  // namespace

Tissue tissueAt(double x, double y, double z) {
  // Body outline, subcutaneous fat, muscular wall (with ribs).
  if (sq(x / 165.0) + sq((y - 10.0) / 115.0) > 1.0) return Tissue::Air;
  if (sq(x / 150.0) + sq((y - 10.0) / 100.0) > 1.0) return Tissue::Fat;
  if (sq(x / 140.0) + sq((y - 10.0) / 90.0) > 1.0) {
    // Ribs above the kidneys' lower poles, sloping down anteriorly, 26 mm pitch.
    if (z > -95.0) {
      const double phase = std::fmod(z - 0.22 * (y - 10.0) + 1000.0, 26.0);
      const bool anteriorGap = std::abs(x) < 45.0 && y < 10.0;
      if (phase < 9.0 && !anteriorGap) return Tissue::CorticalBone;
    }
    return Tissue::Muscle;
  }
  // Spine: vertebral bodies with discs every 32 mm, canal, arch, processes.
  const double zz = std::fmod(z + 1024.0, 32.0);
  const bool disc = zz < 6.0;
  const double body = std::hypot(x, y - 55.0);
  if (body <= 18.0)
    return disc ? Tissue::Disc : (body > 15.5 ? Tissue::CorticalBone : Tissue::CancellousBone);
  const double canal = std::hypot(x, y - 82.0);
  if (canal <= 8.0) return Tissue::Csf;
  if (!disc) {
    if (canal <= 13.0) return Tissue::CorticalBone;
    if (std::abs(x) <= 4.0 && y >= 82.0 && y <= 104.0) return Tissue::CorticalBone;
    if (zz > 12.0 && zz < 24.0 && std::abs(y - 76.0) <= 4.0 && std::abs(x) >= 12.0 && std::abs(x) <= 38.0)
      return Tissue::CorticalBone;
  }
  if (sq((std::abs(x) - 32.0) / 22.0) + sq((y - 88.0) / 18.0) <= 1.0) return Tissue::Muscle;  // paraspinal
  // Great vessels.
  if (std::hypot(x - 14.0, y - 28.0) <= 11.0) return Tissue::Aorta;
  if (std::hypot(x + 20.0, y - 26.0) <= 12.0) return Tissue::Ivc;
  // Kidneys: cortex shell, medulla, pelvis (medial).
  for (int side = -1; side <= 1; side += 2) {
    const double cx = 72.0 * side;
    const double cz = side < 0 ? -108.0 : -100.0;
    const double q = ellipsoid(x, y, z, cx, 52.0, cz, 28.0, 22.0, 50.0);
    if (q <= 1.0) {
      if (ellipsoid(x, y, z, cx - 14.0 * side, 50.0, cz, 10.0, 8.0, 16.0) <= 1.0) return Tissue::RenalPelvis;
      return q > 0.64 ? Tissue::KidneyCortex : Tissue::KidneyMedulla;
    }
  }
  for (const Tube& t : kTubes)
    if (segmentDistance(x, y, z, t.a, t.b) <= t.radius) return t.tissue;
  if (ellipsoid(x, y, z, -50.0, 0.0, -35.0, 85.0, 75.0, 70.0) <= 1.0) return Tissue::Liver;
  if (ellipsoid(x, y, z, 88.0, 38.0, -40.0, 32.0, 38.0, 45.0) <= 1.0) return Tissue::Spleen;
  const double st = ellipsoid(x, y, z, 45.0, -45.0, -35.0, 42.0, 32.0, 40.0);
  if (st <= 1.0) {
    if (st > 0.72) return Tissue::StomachWall;
    return y < -53.0 ? Tissue::StomachGas : Tissue::StomachWall;  // supine: gas rises anteriorly
  }
  // Bowel loops in mesenteric fat.
  if (std::sin(x / 9.0) * std::sin(y / 9.0) * std::sin(z / 11.0) > 0.25) return Tissue::Bowel;
  return Tissue::AbdominalFat;
}

double ctHu(Tissue t) {
  switch (t) {
    case Tissue::Air:
      return -1000;
    case Tissue::Fat:
      return -100;
    case Tissue::Muscle:
      return 50;
    case Tissue::AbdominalFat:
      return -90;
    case Tissue::Bowel:
      return 30;
    case Tissue::Liver:
      return 60;
    case Tissue::Spleen:
      return 48;
    case Tissue::StomachWall:
      return 35;
    case Tissue::StomachGas:
      return -950;
    case Tissue::KidneyCortex:
      return 170;
    case Tissue::KidneyMedulla:
      return 110;
    case Tissue::RenalPelvis:
      return 10;
    case Tissue::CorticalBone:
      return 800;
    case Tissue::CancellousBone:
      return 230;
    case Tissue::Disc:
      return 90;
    case Tissue::Csf:
      return 12;
    case Tissue::Aorta:
      return 260;
    case Tissue::Ivc:
      return 150;
    case Tissue::PortalVein:
      return 180;
    case Tissue::HepaticVein:
      return 165;
  }
  return 0;
}

double mrT1(Tissue t) {
  switch (t) {
    case Tissue::Air:
      return 0;
    case Tissue::Fat:
      return 1600;
    case Tissue::Muscle:
      return 450;
    case Tissue::AbdominalFat:
      return 1500;
    case Tissue::Bowel:
      return 500;
    case Tissue::Liver:
      return 800;
    case Tissue::Spleen:
      return 550;
    case Tissue::StomachWall:
      return 480;
    case Tissue::StomachGas:
      return 0;
    case Tissue::KidneyCortex:
      return 700;
    case Tissue::KidneyMedulla:
      return 450;
    case Tissue::RenalPelvis:
      return 150;
    case Tissue::CorticalBone:
      return 50;
    case Tissue::CancellousBone:
      return 1100;
    case Tissue::Disc:
      return 400;
    case Tissue::Csf:
      return 150;
    case Tissue::Aorta:
      return 80;  // flow void
    case Tissue::Ivc:
      return 300;
    case Tissue::PortalVein:
      return 260;
    case Tissue::HepaticVein:
      return 250;
  }
  return 0;
}

std::vector<ScanImage> ctSlices() {
  ScanHeader h = baseHeader("CT", "1.2.840.10008.5.1.4.1.1.2");
  setStudy(h, "1.1", "1.1.1", "20261102", "093000", "CT abdomen with contrast (phantom)",
           "Abdomen portal venous 1.5 mm", 3);
  h.rescaleIntercept = -1024.0;
  h.rescaleSlope = 1.0;
  h.window = Window{40.0, 400.0};
  h.paddingValue = 0.0;
  auto slices = axialSeries(h, {kCtSize, kCtSlices, kCtSpacing, kCtSpacing, kCtFirstSliceZ}, &ctHu, 8.0, 1u,
                            true, -1024.0, 3071.0);
  for (unsigned k = 0; k < slices.size(); ++k) {
    // Scanned head to feet: instance 1 is the most superior slice.
    const unsigned instance = kCtSlices - k;
    slices[k].header.instanceNumber = static_cast<int>(instance);
    slices[k].header.sopInstanceUid = uid("1.1.1." + std::to_string(instance));
  }
  return slices;
}

// The same acquisition reconstructed thick with a sharp (bone) kernel: twice the
// slice spacing over the same range, more noise (a sharp kernel passes more of
// it), shown in the bone window.
std::vector<ScanImage> ctBoneSlices() {
  ScanHeader h = baseHeader("CT", "1.2.840.10008.5.1.4.1.1.2");
  setStudy(h, "1.1", "1.1.2", "20261102", "093000", "CT abdomen with contrast (phantom)", "Abdomen bone 3 mm",
           4);
  h.rescaleIntercept = -1024.0;
  h.rescaleSlope = 1.0;
  h.window = Window{400.0, 1800.0};
  h.paddingValue = 0.0;
  const double zFirst = kCtFirstSliceZ + (kCtBoneSliceSpacing - kCtSpacing) / 2.0;  // same slab as the 1.5 mm
  auto slices = axialSeries(h, {kCtSize, kCtBoneSlices, kCtSpacing, kCtBoneSliceSpacing, zFirst}, &ctHu,
                            kCtBoneNoiseHu, 3u, true, -1024.0, 3071.0);
  for (unsigned k = 0; k < slices.size(); ++k) {
    const unsigned instance = kCtBoneSlices - k;
    slices[k].header.instanceNumber = static_cast<int>(instance);
    slices[k].header.sopInstanceUid = uid("1.1.2." + std::to_string(instance));
  }
  return slices;
}

std::vector<ScanImage> mrSlices() {
  ScanHeader h = baseHeader("MR", "1.2.840.10008.5.1.4.1.1.4");
  setStudy(h, "1.2", "1.2.1", "20261020", "141500", "MR abdomen (phantom)", "T1 3D axial 3 mm", 5);
  h.window = Window{800.0, 1600.0};
  auto slices = axialSeries(h, {kMrSize, kMrSlices, kMrSpacing, kMrSpacing, -148.5}, &mrT1, 20.0, 2u, false,
                            0.0, 4095.0);
  for (unsigned k = 0; k < slices.size(); ++k) {
    slices[k].header.instanceNumber = static_cast<int>(k + 1);
    slices[k].header.sopInstanceUid = uid("1.2.1." + std::to_string(k + 1));
  }
  return slices;
}

std::vector<ScanImage> dxImages() {
  const Projection ap{320, 224, 1.25, false};
  const Projection lat{224, 224, 1.25, true};
  const Projection old{160, 112, 2.5, false};
  std::vector<ScanImage> out;
  out.push_back(dxImage(ap, project(ap), 520.0, 12, false));
  out.push_back(dxImage(lat, project(lat), 520.0, 12, true));
  out.push_back(dxImage(old, project(old), 32.0, 8, false));
  setStudy(out[0].header, "1.3", "1.3.1", "20261105", "081000", "Abdomen X-ray (phantom)",
           "Abdomen AP + lateral", 1);
  setStudy(out[1].header, "1.3", "1.3.1", "20261105", "081000", "Abdomen X-ray (phantom)",
           "Abdomen AP + lateral", 1);
  setStudy(out[2].header, "1.4", "1.4.1", "20260914", "103000", "Abdomen X-ray (phantom)",
           "Abdomen AP (previous)", 1);
  out[0].header.instanceNumber = 1;
  out[1].header.instanceNumber = 2;
  out[2].header.instanceNumber = 1;
  out[0].header.sopInstanceUid = uid("1.3.1.1");
  out[1].header.sopInstanceUid = uid("1.3.1.2");
  out[2].header.sopInstanceUid = uid("1.4.1.1");
  return out;
}

SeriesVolume ctVolume() {
  auto v = buildSeriesVolume(ctSlices());
  return std::move(v.value());
}

SeriesVolume ctBoneVolume() {
  auto v = buildSeriesVolume(ctBoneSlices());
  return std::move(v.value());
}

SeriesVolume mrVolume() {
  auto v = buildSeriesVolume(mrSlices());
  return std::move(v.value());
}

Result<std::vector<std::filesystem::path>> write(const std::filesystem::path& dir) {
  std::error_code ec;
  for (const char* sub : {"CT", "CTB", "MR", "DX"}) {
    std::filesystem::create_directories(dir / sub, ec);
    if (ec) return makeError((dir / sub).string() + ": cannot create directory: " + ec.message());
  }
  std::vector<std::filesystem::path> written;
  auto number = [](unsigned n) {
    std::string s = std::to_string(n);
    return std::string(4 - std::min<std::size_t>(4, s.size()), '0') + s;
  };
  DicomWriteOptions volumeOptions;
  volumeOptions.frameOfReferenceUid = kFrameOfReference;
  {
    DicomWriteOptions o = volumeOptions;
    o.imageType = "ORIGINAL\\PRIMARY\\AXIAL";
    o.windowExplanation = "ABDOMEN\\BONE";
    o.extraWindowCentre = "400";
    o.extraWindowWidth = "1800";
    for (const ScanImage& s : ctSlices()) {
      const auto path = dir / "CT" / ("CT" + number(static_cast<unsigned>(s.header.instanceNumber)));
      if (auto st = writeScanImage(s, path, o); !st) return st.error();
      written.push_back(path);
    }
  }
  {
    DicomWriteOptions o = volumeOptions;
    o.imageType = "ORIGINAL\\PRIMARY\\AXIAL";  // reconstructed from the same raw data
    o.windowExplanation = "BONE\\ABDOMEN";
    o.extraWindowCentre = "40";
    o.extraWindowWidth = "400";
    for (const ScanImage& s : ctBoneSlices()) {
      const auto path = dir / "CTB" / ("CB" + number(static_cast<unsigned>(s.header.instanceNumber)));
      if (auto st = writeScanImage(s, path, o); !st) return st.error();
      written.push_back(path);
    }
  }
  {
    DicomWriteOptions o = volumeOptions;
    o.imageType = "ORIGINAL\\PRIMARY\\AXIAL";
    for (const ScanImage& s : mrSlices()) {
      const auto path = dir / "MR" / ("MR" + number(static_cast<unsigned>(s.header.instanceNumber)));
      if (auto st = writeScanImage(s, path, o); !st) return st.error();
      written.push_back(path);
    }
  }
  const auto dx = dxImages();
  const char* views[] = {"AP", "LL", "AP"};
  const char* orient[] = {"L\\F", "P\\F", "L\\F"};
  for (std::size_t i = 0; i < dx.size(); ++i) {
    DicomWriteOptions o;
    o.viewPosition = views[i];
    o.patientOrientation = orient[i];
    const auto path = dir / "DX" / ("DX" + number(static_cast<unsigned>(i + 1)));
    if (auto st = writeScanImage(dx[i], path, o); !st) return st.error();
    written.push_back(path);
  }
  return written;
}

}  // namespace ts::scans::phantom
