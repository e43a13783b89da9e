// Header extraction: ScanHeader from a GDCM file (read up to Pixel Data).
#include <gdcmImageHelper.h>
#include <gdcmMediaStorage.h>
#include <gdcmPhotometricInterpretation.h>
#include <gdcmReader.h>
#include <gdcmSequenceOfItems.h>
#include <gdcmTransferSyntax.h>
#include <gdcmUIDs.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

#include "gdcm_support.hpp"
#include "preflight.hpp"
#include "scan_header_parse.hpp"

namespace ts::scans {

std::string ScanHeader::bestDate() const {
  if (!seriesDate.empty()) return seriesDate;
  if (!studyDate.empty()) return studyDate;
  return contentDate;
}

namespace detail {
namespace {

// The nested data set of item 1 of sequence `tag` in `ds`, or nullptr.
const gdcm::DataSet* firstItem(const gdcm::DataSet& ds, const gdcm::Tag& tag) {
  if (!ds.FindDataElement(tag)) return nullptr;
  gdcm::SmartPointer<gdcm::SequenceOfItems> sq = ds.GetDataElement(tag).GetValueAsSQ();
  if (!sq || sq->GetNumberOfItems() == 0) return nullptr;
  return &sq->GetItem(1).GetNestedDataSet();
}

std::optional<VoiLut> parseVoiLut(const gdcm::DataSet& ds, bool pixelSigned) {
  const gdcm::DataSet* lutItem = firstItem(ds, gdcm::Tag(0x0028, 0x3010));
  if (lutItem == nullptr) return std::nullopt;
  const gdcm::DataSet& item = *lutItem;
  const auto desc = rawBytes(item, gdcm::Tag(0x0028, 0x3002));
  const auto data = rawBytes(item, gdcm::Tag(0x0028, 0x3006));
  if (!desc || desc->size() < 6 || !data) return std::nullopt;
  auto u16 = [&](std::size_t i) { return static_cast<unsigned>((*desc)[2 * i] | ((*desc)[2 * i + 1] << 8)); };
  unsigned entries = u16(0);
  if (entries == 0) entries = 65536;
  const unsigned rawFirst = u16(1);
  const double first = pixelSigned ? static_cast<double>(static_cast<std::int16_t>(rawFirst)) : rawFirst;
  const unsigned bits = u16(2);
  if (bits == 0 || bits > 16) return std::nullopt;
  VoiLut lut;
  lut.firstMapped = first;
  lut.bits = bits;
  if (data->size() >= entries * 2u) {
    lut.data.resize(entries);
    for (unsigned i = 0; i < entries; ++i)
      lut.data[i] = static_cast<std::uint16_t>((*data)[2 * i] | ((*data)[2 * i + 1] << 8));
  } else if (data->size() >= entries && bits <= 8) {
    lut.data.resize(entries);
    for (unsigned i = 0; i < entries; ++i) lut.data[i] = (*data)[i];
  } else {
    return std::nullopt;
  }
  return lut;
}

unsigned unsignedValue(const gdcm::DataSet& ds, const gdcm::Tag& tag, unsigned fallback) {
  // US values: 2 bytes in host order as GDCM holds them.
  const auto raw = rawBytes(ds, tag);
  if (!raw || raw->size() < 2) return fallback;
  return static_cast<unsigned>((*raw)[0] | ((*raw)[1] << 8));
}

std::array<double, 3> cross(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Per-frame Functional Groups (5200,9230) of an enhanced multi-frame image:
// Plane Position (0020,9113) and Pixel Value Transformation (0028,9145) of
// every frame; a group absent from a frame's item comes from the Shared
// Functional Groups (5200,9229). All or nothing: a position missing for any
// frame leaves framePositions empty (the file is then not a volume).
Status parsePerFrameGroups(const gdcm::DataSet& ds, ScanHeader& h) {
  const gdcm::Tag perFrameTag(0x5200, 0x9230), sharedTag(0x5200, 0x9229);
  const gdcm::DataSet* shared = firstItem(ds, sharedTag);
  if (!ds.FindDataElement(perFrameTag)) return {};
  gdcm::SmartPointer<gdcm::SequenceOfItems> perFrame = ds.GetDataElement(perFrameTag).GetValueAsSQ();
  if (!perFrame) return {};
  if (perFrame->GetNumberOfItems() != h.frames)
    return makeError("Per-frame Functional Groups hold " + std::to_string(perFrame->GetNumberOfItems()) +
                     " items for " + std::to_string(h.frames) + " frames");
  const gdcm::Tag positionSq(0x0020, 0x9113), orientationSq(0x0020, 0x9116), transformSq(0x0028, 0x9145);
  auto group = [&](const gdcm::DataSet& item, const gdcm::Tag& tag) {
    const gdcm::DataSet* g = firstItem(item, tag);
    return g != nullptr ? g : (shared != nullptr ? firstItem(*shared, tag) : nullptr);
  };
  // Pixel Measures and Plane Orientation, read here rather than through GDCM's
  // helpers (which fall back to 1 mm when the SOP class is not one they know).
  const gdcm::DataSet* firstFrame = &perFrame->GetItem(1).GetNestedDataSet();
  if (const gdcm::DataSet* measures = group(*firstFrame, gdcm::Tag(0x0028, 0x9110))) {
    const auto sp = numberValues(*measures, gdcm::Tag(0x0028, 0x0030));
    if (sp.size() == 2 && sp[0] > 0.0 && sp[1] > 0.0 && std::isfinite(sp[0]) && std::isfinite(sp[1])) {
      h.geometry.hasSpacing = true;
      h.geometry.spacingY = sp[0];
      h.geometry.spacingX = sp[1];
    }
    if (const auto th = firstNumber(*measures, gdcm::Tag(0x0018, 0x0050)); th && *th > 0.0)
      h.geometry.sliceThickness = *th;
  }
  std::vector<std::array<double, 3>> positions;
  std::vector<std::array<double, 2>> rescale;
  std::vector<double> firstOrientation;
  bool allRescale = true;
  for (gdcm::SequenceOfItems::SizeType i = 1; i <= perFrame->GetNumberOfItems(); ++i) {
    const gdcm::DataSet& item = perFrame->GetItem(i).GetNestedDataSet();
    if (const gdcm::DataSet* pos = group(item, positionSq)) {
      const auto p = numberValues(*pos, gdcm::Tag(0x0020, 0x0032));
      if (p.size() == 3 && std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
        positions.push_back({p[0], p[1], p[2]});
    }
    if (const gdcm::DataSet* ori = group(item, orientationSq)) {
      const auto o = numberValues(*ori, gdcm::Tag(0x0020, 0x0037));
      if (firstOrientation.empty()) {
        firstOrientation = o;
      } else if (o.size() != firstOrientation.size()) {
        h.frameOrientationsDiffer = true;
      } else {
        for (std::size_t k = 0; k < o.size(); ++k)
          if (std::abs(o[k] - firstOrientation[k]) > 1e-4) h.frameOrientationsDiffer = true;
      }
    }
    const gdcm::DataSet* tr = group(item, transformSq);
    const auto slope = tr ? firstNumber(*tr, gdcm::Tag(0x0028, 0x1053)) : std::nullopt;
    const auto intercept = tr ? firstNumber(*tr, gdcm::Tag(0x0028, 0x1052)) : std::nullopt;
    if (slope && intercept && *slope != 0.0 && std::isfinite(*slope) && std::isfinite(*intercept))
      rescale.push_back({*slope, *intercept});
    else
      allRescale = false;
  }
  if (positions.size() == h.frames) h.framePositions = std::move(positions);
  if (allRescale && rescale.size() == h.frames) h.frameRescale = std::move(rescale);
  return {};
}

}  // namespace

Result<ScanHeader> headerFromFile(const gdcm::File& file, const std::filesystem::path& path,
                                  bool hasPixelData) {
  const gdcm::DataSet& ds = file.GetDataSet();
  ScanHeader h;
  h.path = path;
  h.sopClassUid = stringValue(ds, gdcm::Tag(0x0008, 0x0016));
  h.sopInstanceUid = stringValue(ds, gdcm::Tag(0x0008, 0x0018));
  h.studyInstanceUid = stringValue(ds, gdcm::Tag(0x0020, 0x000D));
  h.seriesInstanceUid = stringValue(ds, gdcm::Tag(0x0020, 0x000E));
  h.modality = stringValue(ds, gdcm::Tag(0x0008, 0x0060));
  h.studyDescription = stringValue(ds, gdcm::Tag(0x0008, 0x1030));
  h.seriesDescription = stringValue(ds, gdcm::Tag(0x0008, 0x103E));
  h.studyDate = stringValue(ds, gdcm::Tag(0x0008, 0x0020));
  h.studyTime = stringValue(ds, gdcm::Tag(0x0008, 0x0030));
  h.seriesDate = stringValue(ds, gdcm::Tag(0x0008, 0x0021));
  h.seriesTime = stringValue(ds, gdcm::Tag(0x0008, 0x0031));
  h.contentDate = stringValue(ds, gdcm::Tag(0x0008, 0x0023));
  h.seriesNumber = static_cast<int>(firstNumber(ds, gdcm::Tag(0x0020, 0x0011)).value_or(0));
  h.instanceNumber = static_cast<int>(firstNumber(ds, gdcm::Tag(0x0020, 0x0013)).value_or(0));

  const gdcm::TransferSyntax ts = file.GetHeader().GetDataSetTransferSyntax();
  if (ts.GetString() != nullptr) h.transferSyntaxUid = ts.GetString();
  gdcm::UIDs uid;
  if (!h.transferSyntaxUid.empty() && uid.SetFromUID(h.transferSyntaxUid.c_str()) && uid.GetName() != nullptr)
    h.transferSyntaxName = uid.GetName();

  if (!hasPixelData) {
    std::string kind = h.sopClassUid;
    gdcm::UIDs sop;
    if (!kind.empty() && sop.SetFromUID(kind.c_str()) && sop.GetName() != nullptr) kind = sop.GetName();
    if (kind.empty()) kind = "unknown SOP class";
    return makeError("not an image: no Pixel Data (" + printable(kind) +
                     (h.modality.empty() ? "" : ", modality " + printable(h.modality)) + ")");
  }

  h.photometric = stringValue(ds, gdcm::Tag(0x0028, 0x0004));
  h.rows = unsignedValue(ds, gdcm::Tag(0x0028, 0x0010), 0);
  h.columns = unsignedValue(ds, gdcm::Tag(0x0028, 0x0011), 0);
  const auto frames = firstNumber(ds, gdcm::Tag(0x0028, 0x0008));
  if (frames && (*frames < 1.0 || *frames > 1.0e6 || std::floor(*frames) != *frames))
    return makeError("Number of Frames " + std::to_string(*frames) + " is invalid");
  h.frames = frames ? static_cast<unsigned>(*frames) : 1u;
  h.samplesPerPixel = unsignedValue(ds, gdcm::Tag(0x0028, 0x0002), 1);
  h.bitsAllocated = unsignedValue(ds, gdcm::Tag(0x0028, 0x0100), 0);
  h.bitsStored = unsignedValue(ds, gdcm::Tag(0x0028, 0x0101), h.bitsAllocated);
  h.highBit = unsignedValue(ds, gdcm::Tag(0x0028, 0x0102), h.bitsStored > 0 ? h.bitsStored - 1 : 0);
  h.pixelSigned = unsignedValue(ds, gdcm::Tag(0x0028, 0x0103), 0) == 1;
  h.planarConfiguration = unsignedValue(ds, gdcm::Tag(0x0028, 0x0006), 0);

  if (h.rows == 0 || h.columns == 0) return makeError("Rows/Columns missing or zero");
  if (h.bitsAllocated != 1 && h.bitsAllocated != 8 && h.bitsAllocated != 16 && h.bitsAllocated != 32)
    return makeError("Bits Allocated " + std::to_string(h.bitsAllocated) +
                     " is not supported (1, 8, 16 or 32)");
  // PS3.5 8.1.1: High Bit is Bits Stored - 1 (GDCM's raw codec asserts on some
  // other pairs: tests/fuzz/corpus/dicom/bits_stored_1_high_bit_7.dcm).
  if (h.bitsStored == 0 || h.bitsStored > h.bitsAllocated || h.highBit + 1 != h.bitsStored)
    return makeError("Bits Stored " + std::to_string(h.bitsStored) + " / High Bit " +
                     std::to_string(h.highBit) + " inconsistent with Bits Allocated " +
                     std::to_string(h.bitsAllocated) + " (PS3.5 8.1.1: High Bit is Bits Stored - 1)");
  if (h.samplesPerPixel != 1 && h.samplesPerPixel != 3)
    return makeError("Samples per Pixel " + std::to_string(h.samplesPerPixel) + " is not supported (1 or 3)");
  // Enumerated values (PS3.3 C.7.6.3.1.3, C.7.6.3.1): GDCM asserts on others.
  if (h.planarConfiguration > 1)
    return makeError("Planar Configuration " + std::to_string(h.planarConfiguration) +
                     " is not 0 or 1 (PS3.3 C.7.6.3.1.3)");
  if (const unsigned pr = unsignedValue(ds, gdcm::Tag(0x0028, 0x0103), 0); pr > 1)
    return makeError("Pixel Representation " + std::to_string(pr) + " is not 0 or 1 (PS3.3 C.7.6.3.1)");
  if (h.photometric.empty()) h.photometric = h.samplesPerPixel == 3 ? "RGB" : "MONOCHROME2";
  // PS3.3 C.7.6.3.1.2's defined terms, spelt exactly (GDCM's own lookup also takes a prefix,
  // "PALETTE COL"), that GDCM knows: its raw codec asserts on any other.
  static constexpr std::array<std::string_view, 13> kDefinedTerms = {
      "MONOCHROME1",  "MONOCHROME2",     "PALETTE COLOR",   "RGB",     "HSV",    "ARGB", "CMYK", "YBR_FULL",
      "YBR_FULL_422", "YBR_PARTIAL_422", "YBR_PARTIAL_420", "YBR_ICT", "YBR_RCT"};
  const auto pi = gdcm::PhotometricInterpretation::GetPIType(h.photometric.c_str());
  if (std::find(kDefinedTerms.begin(), kDefinedTerms.end(), h.photometric) == kDefinedTerms.end() ||
      pi == gdcm::PhotometricInterpretation::UNKNOWN || pi == gdcm::PhotometricInterpretation::PI_END)
    return makeError("Photometric Interpretation \"" + printable(h.photometric) +
                     "\" is not a defined term (PS3.3 C.7.6.3.1.2)");
  // PALETTE COLOR needs its three lookup tables (PS3.3 C.7.6.3.1.5, C.7.9): each colour's
  // descriptor and its data or segmented data. GDCM's pixmap reader asserts without them.
  if (pi == gdcm::PhotometricInterpretation::PALETTE_COLOR) {
    for (std::uint16_t c = 0; c < 3; ++c) {
      const bool descriptor = ds.FindDataElement(gdcm::Tag(0x0028, static_cast<std::uint16_t>(0x1101 + c)));
      const bool data = ds.FindDataElement(gdcm::Tag(0x0028, static_cast<std::uint16_t>(0x1201 + c))) ||
                        ds.FindDataElement(gdcm::Tag(0x0028, static_cast<std::uint16_t>(0x1221 + c)));
      if (!descriptor || !data)
        return makeError(std::string("PALETTE COLOR without its ") + "RGB"[c] +
                         " palette lookup table (descriptor (0028,110" + std::to_string(1 + c) +
                         ") and data (0028,120" + std::to_string(1 + c) + ") or (0028,122" +
                         std::to_string(1 + c) + "), PS3.3 C.7.9)");
    }
  }

  // Rescale: classic tags, else (enhanced multi-frame) what GDCM finds in
  // the functional groups.
  const auto slope = firstNumber(ds, gdcm::Tag(0x0028, 0x1053));
  const auto intercept = firstNumber(ds, gdcm::Tag(0x0028, 0x1052));
  if (slope || intercept) {
    h.rescaleSlope = slope.value_or(1.0);
    h.rescaleIntercept = intercept.value_or(0.0);
  } else if (ds.FindDataElement(gdcm::Tag(0x5200, 0x9229))) {
    const std::vector<double> is = gdcm::ImageHelper::GetRescaleInterceptSlopeValue(file);
    if (is.size() == 2) {
      h.rescaleIntercept = is[0];
      h.rescaleSlope = is[1];
    }
  }
  if (h.rescaleSlope == 0.0 || !std::isfinite(h.rescaleSlope) || !std::isfinite(h.rescaleIntercept))
    return makeError("Rescale Slope/Intercept invalid");
  if (h.modality == "RTDOSE" && ds.FindDataElement(gdcm::Tag(0x3004, 0x000E))) {
    const auto scaling = firstNumber(ds, gdcm::Tag(0x3004, 0x000E));
    if (!scaling || *scaling <= 0.0 || !std::isfinite(*scaling))
      return makeError("Dose Grid Scaling (3004,000e) \"" +
                       printable(stringValue(ds, gdcm::Tag(0x3004, 0x000E))) + "\" is not a positive number");
    h.doseGridScaling = *scaling;
  }
  // Grid Frame Offset Vector: VM 2-n (PS3.3 C.8.8.3.2); GDCM's image reader asserts on fewer.
  if (ds.FindDataElement(gdcm::Tag(0x3004, 0x000C))) {
    const std::size_t n = numberValues(ds, gdcm::Tag(0x3004, 0x000C)).size();
    if (n < 2)
      return makeError("Grid Frame Offset Vector (3004,000c) has " + std::to_string(n) +
                       " numeric value(s), at least 2 are required (VM 2-n, PS3.3 C.8.8.3.2)");
  }

  const auto wc = numberValues(ds, gdcm::Tag(0x0028, 0x1050));
  const auto ww = numberValues(ds, gdcm::Tag(0x0028, 0x1051));
  if (!wc.empty() && !ww.empty() && ww.front() > 0.0) h.window = Window{wc.front(), ww.front()};
  h.voiLut = parseVoiLut(ds, h.pixelSigned);

  if (const auto pad = rawBytes(ds, gdcm::Tag(0x0028, 0x0120)); pad && pad->size() >= 2) {
    const unsigned raw = (*pad)[0] | ((*pad)[1] << 8);
    h.paddingValue = h.pixelSigned ? static_cast<double>(static_cast<std::int16_t>(raw)) : raw;
    if (const auto lim = rawBytes(ds, gdcm::Tag(0x0028, 0x0121)); lim && lim->size() >= 2) {
      const unsigned rl = (*lim)[0] | ((*lim)[1] << 8);
      h.paddingRangeLimit = h.pixelSigned ? static_cast<double>(static_cast<std::int16_t>(rl)) : rl;
    }
  }

  PlaneGeometry& g = h.geometry;
  const auto ipp = numberValues(ds, gdcm::Tag(0x0020, 0x0032));
  const auto iop = numberValues(ds, gdcm::Tag(0x0020, 0x0037));
  auto spacing = numberValues(ds, gdcm::Tag(0x0028, 0x0030));
  if (spacing.size() != 2)
    spacing = numberValues(ds, gdcm::Tag(0x0018, 0x1164));  // Imager Pixel Spacing (DX/CR)
  const bool enhanced =
      ds.FindDataElement(gdcm::Tag(0x5200, 0x9229)) || ds.FindDataElement(gdcm::Tag(0x5200, 0x9230));
  if (ipp.size() == 3) {
    g.hasPosition = true;
    g.position = {ipp[0], ipp[1], ipp[2]};
  } else if (enhanced) {
    const auto o = gdcm::ImageHelper::GetOriginValue(file);
    if (o.size() == 3) {
      g.hasPosition = true;
      g.position = {o[0], o[1], o[2]};
    }
  }
  std::vector<double> dir = iop;
  if (dir.size() != 6 && enhanced) dir = gdcm::ImageHelper::GetDirectionCosinesValue(file);
  if (dir.size() == 6) {
    std::array<double, 3> r{dir[0], dir[1], dir[2]};
    std::array<double, 3> c{dir[3], dir[4], dir[5]};
    const double nr = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    const double nc = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    const auto n = cross(r, c);
    const double nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (nr > 1e-6 && nc > 1e-6 && nn > 1e-6) {
      for (int i = 0; i < 3; ++i) {
        r[static_cast<std::size_t>(i)] /= nr;
        c[static_cast<std::size_t>(i)] /= nc;
      }
      g.hasOrientation = true;
      g.rowDirection = r;
      g.columnDirection = c;
    }
  }
  if (spacing.size() == 2 && spacing[0] > 0.0 && spacing[1] > 0.0) {
    g.hasSpacing = true;
    g.spacingY = spacing[0];
    g.spacingX = spacing[1];
  } else if (enhanced) {
    const auto s = gdcm::ImageHelper::GetSpacingValue(file);
    if (s.size() >= 2 && s[0] > 0.0 && s[1] > 0.0) {
      g.hasSpacing = true;
      g.spacingX = s[0];
      g.spacingY = s[1];
    }
  }
  g.sliceThickness = firstNumber(ds, gdcm::Tag(0x0018, 0x0050)).value_or(0.0);
  if (enhanced && h.frames > 1) {
    if (auto st = parsePerFrameGroups(ds, h); !st) return st.error();
  }
  return h;
}

}  // namespace detail

namespace detail {

Result<ScanHeader> readHeaderAfterPreflight(const std::filesystem::path& path, const PreflightInfo& pre) {
  const std::string name = path.string();
  gdcm::Reader reader;
  reader.SetFileName(name.c_str());
  bool ok = false;
  try {
    ok = reader.ReadUpToTag(gdcm::Tag(0x7FE0, 0x0010));
  } catch (const std::exception& e) {
    return makeError(name + ": GDCM failed to parse the header (" + e.what() + ")");
  }
  if (!ok) return makeError(name + ": not a readable DICOM file (GDCM could not parse the header)");
  // ReadUpToTag stops before Pixel Data, so its presence comes from the preflight
  // (a deflated data set cannot be walked: assume present, the full read checks).
  auto h = headerFromFile(reader.GetFile(), path, pre.hasPixelData || pre.deflated);
  if (!h) return makeError(name + ": " + h.message());
  return h;
}

}  // namespace detail

Result<ScanHeader> readScanHeader(const std::filesystem::path& path) {
  detail::quietGdcm();
  auto pre = detail::preflight(path);
  if (!pre) return makeError(path.string() + ": " + pre.message());
  return detail::readHeaderAfterPreflight(path, *pre);
}

}  // namespace ts::scans
