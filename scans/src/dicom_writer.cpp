#include "scans/dicom_writer.hpp"

#include <gdcmAttribute.h>
#include <gdcmDataElement.h>
#include <gdcmFile.h>
#include <gdcmFileMetaInformation.h>
#include <gdcmItem.h>
#include <gdcmSequenceOfItems.h>
#include <gdcmTransferSyntax.h>
#include <gdcmWriter.h>

#include <array>
#include <cmath>
#include <cstring>
#include <sstream>

#include "core/atomic_file.hpp"
#include "gdcm_support.hpp"
#include "stored_samples.hpp"

namespace ts::scans {
namespace {

void put(gdcm::DataSet& ds, std::uint16_t g, std::uint16_t e, gdcm::VR vr, std::string value) {
  if (value.size() % 2 != 0) value.push_back(vr == gdcm::VR::UI ? '\0' : ' ');
  gdcm::DataElement de(gdcm::Tag(g, e));
  de.SetVR(vr);
  de.SetByteValue(value.data(), static_cast<std::uint32_t>(value.size()));
  ds.Replace(de);
}

void putUs(gdcm::DataSet& ds, std::uint16_t g, std::uint16_t e, unsigned value, gdcm::VR vr = gdcm::VR::US) {
  const auto v = static_cast<std::uint16_t>(value);
  gdcm::DataElement de(gdcm::Tag(g, e));
  de.SetVR(vr);
  de.SetByteValue(reinterpret_cast<const char*>(&v), 2);
  ds.Replace(de);
}

std::string ds(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  std::string out = s.str();
  if (out.size() > 16) {  // DS is at most 16 characters
    std::ostringstream t;
    t.precision(8);
    t << v;
    out = t.str();
  }
  return out;
}

std::string dsList(std::initializer_list<double> values) {
  std::string out;
  for (double v : values) {
    if (!out.empty()) out += '\\';
    out += ds(v);
  }
  return out;
}

// A sequence of the given items as data element `tag` of `ds`.
void putSequence(gdcm::DataSet& ds, std::uint16_t g, std::uint16_t e,
                 const std::vector<gdcm::DataSet>& items) {
  gdcm::SmartPointer<gdcm::SequenceOfItems> sq = new gdcm::SequenceOfItems();
  sq->SetLengthToUndefined();
  for (const gdcm::DataSet& nested : items) {
    gdcm::Item item;
    item.SetVLToUndefined();
    item.SetNestedDataSet(nested);
    sq->AddItem(item);
  }
  gdcm::DataElement de(gdcm::Tag(g, e));
  de.SetVR(gdcm::VR::SQ);
  de.SetValue(*sq);
  de.SetVLToUndefined();
  ds.Replace(de);
}

// A data set holding one sequence of one item.
gdcm::DataSet wrapped(std::uint16_t g, std::uint16_t e, const gdcm::DataSet& item) {
  gdcm::DataSet out;
  putSequence(out, g, e, {item});
  return out;
}

// RT Dose module (PS3.3 C.8.8.3): physical dose in Gy, Dose Grid Scaling and,
// for a multi-frame grid, frame offsets of Slice Thickness along the normal.
void putRtDose(gdcm::DataSet& d, const ScanHeader& h) {
  put(d, 0x3004, 0x0002, gdcm::VR::CS, "GY");
  put(d, 0x3004, 0x0004, gdcm::VR::CS, "PHYSICAL");
  put(d, 0x3004, 0x000A, gdcm::VR::CS, "PLAN");
  put(d, 0x3004, 0x000E, gdcm::VR::DS, ds(*h.doseGridScaling));
  if (h.frames > 1) {
    std::string offsets;
    for (unsigned f = 0; f < h.frames; ++f)
      offsets += (f == 0 ? "" : "\\") + ds(f * h.geometry.sliceThickness);
    put(d, 0x3004, 0x000C, gdcm::VR::DS, offsets);
    const std::array<std::uint16_t, 2> pointer{0x3004, 0x000C};  // Frame Increment Pointer -> offsets
    gdcm::DataElement de(gdcm::Tag(0x0028, 0x0009));
    de.SetVR(gdcm::VR::AT);
    de.SetByteValue(reinterpret_cast<const char*>(pointer.data()), 4);
    d.Replace(de);
  }
}

}  // namespace

Status writeScanImage(const ScanImage& image, const std::filesystem::path& path, const DicomWriteOptions& o) {
  detail::quietGdcm();
  const ScanHeader& h = image.header;
  const std::string name = path.string();
  if (h.rows == 0 || h.columns == 0 || h.frames == 0)
    return makeError(name + ": cannot write an empty image");
  if (h.bitsAllocated != 8 && h.bitsAllocated != 16 && h.bitsAllocated != 32)
    return makeError(name + ": writer supports Bits Allocated 8, 16, 32");
  const std::size_t samples = static_cast<std::size_t>(h.rows) * h.columns * h.frames * image.samples;
  if (image.values.size() != samples) return makeError(name + ": value count does not match the header");
  const gdcm::TransferSyntax::TSType syntax = gdcm::TransferSyntax::GetTSType(o.transferSyntaxUid.c_str());
  if (syntax != gdcm::TransferSyntax::ExplicitVRLittleEndian &&
      syntax != gdcm::TransferSyntax::ImplicitVRLittleEndian &&
      syntax != gdcm::TransferSyntax::ExplicitVRBigEndian)
    return makeError(name + ": writer supports transfer syntaxes " + kExplicitVrLittleEndian + ", " +
                     kImplicitVrLittleEndian + " and " + kExplicitVrBigEndian + ", not " +
                     o.transferSyntaxUid);

  // Stored values.
  const std::size_t bytesPer = h.bitsAllocated / 8;
  std::vector<char> pixels(samples * bytesPer);
  const double lo = h.pixelSigned ? -std::ldexp(1.0, static_cast<int>(h.bitsStored) - 1) : 0.0;
  const double hi = h.pixelSigned ? std::ldexp(1.0, static_cast<int>(h.bitsStored) - 1) - 1.0
                                  : std::ldexp(1.0, static_cast<int>(h.bitsStored)) - 1.0;
  const bool grey = image.samples == 1;
  const double scale = grey ? h.valueScale() : 1.0;
  // Enhanced multi-frame: Shared and Per-frame Functional Groups instead of the
  // classic geometry and rescale tags.
  const bool enhanced = h.frames > 1 && h.framePositions.size() == h.frames;
  const bool perFrameRescale = enhanced && grey && h.frameRescale.size() == h.frames;
  const std::size_t perFrame = samples / h.frames;
  for (std::size_t i = 0; i < samples; ++i) {
    const double slope = perFrameRescale ? h.frameRescale[i / perFrame][0] : h.rescaleSlope;
    const double intercept = perFrameRescale ? h.frameRescale[i / perFrame][1] : h.rescaleIntercept;
    double stored =
        grey ? std::round((image.values[i] / scale - intercept) / slope) : std::round(image.values[i]);
    if (grey && h.paddingValue && image.isPadding(i)) stored = *h.paddingValue;
    if (stored < lo || stored > hi)
      return makeError(name + ": value " + std::to_string(image.values[i]) + " does not fit " +
                       std::to_string(h.bitsStored) + " stored bits");
    const auto s64 = static_cast<std::int64_t>(stored);
    if (bytesPer == 1) {
      pixels[i] = static_cast<char>(static_cast<std::uint8_t>(s64 & 0xFF));
    } else if (bytesPer == 2) {
      const auto v = static_cast<std::uint16_t>(s64 & 0xFFFF);
      std::memcpy(&pixels[2 * i], &v, 2);
    } else {
      const auto v = static_cast<std::uint32_t>(s64 & 0xFFFFFFFF);
      std::memcpy(&pixels[4 * i], &v, 4);
    }
  }

  const gdcm::VR pixelVr = h.bitsAllocated == 8 ? gdcm::VR::OB : gdcm::VR::OW;
  if (syntax == gdcm::TransferSyntax::ExplicitVRBigEndian)
    detail::reorderWideBigEndianSamples(pixels, detail::vrUnitBytes(pixelVr),
                                        static_cast<unsigned>(bytesPer));

  gdcm::Writer writer;
  gdcm::File& file = writer.GetFile();
  file.GetHeader().SetDataSetTransferSyntax(syntax);
  gdcm::DataSet& d = file.GetDataSet();
  put(d, 0x0008, 0x0008, gdcm::VR::CS, o.imageType);
  put(d, 0x0008, 0x0016, gdcm::VR::UI, h.sopClassUid);
  put(d, 0x0008, 0x0018, gdcm::VR::UI, h.sopInstanceUid);
  put(d, 0x0008, 0x0020, gdcm::VR::DA, h.studyDate);
  put(d, 0x0008, 0x0021, gdcm::VR::DA, h.seriesDate);
  put(d, 0x0008, 0x0023, gdcm::VR::DA, h.contentDate.empty() ? h.seriesDate : h.contentDate);
  put(d, 0x0008, 0x0030, gdcm::VR::TM, h.studyTime);
  put(d, 0x0008, 0x0031, gdcm::VR::TM, h.seriesTime);
  put(d, 0x0008, 0x0033, gdcm::VR::TM, h.seriesTime);
  put(d, 0x0008, 0x0050, gdcm::VR::SH, "");
  put(d, 0x0008, 0x0060, gdcm::VR::CS, h.modality);
  put(d, 0x0008, 0x0070, gdcm::VR::LO, "ToolSight");
  put(d, 0x0008, 0x0090, gdcm::VR::PN, "");
  put(d, 0x0008, 0x1030, gdcm::VR::LO, h.studyDescription);
  put(d, 0x0008, 0x103E, gdcm::VR::LO, h.seriesDescription);
  put(d, 0x0010, 0x0010, gdcm::VR::PN, o.patientName);
  put(d, 0x0010, 0x0020, gdcm::VR::LO, o.patientId);
  put(d, 0x0010, 0x0030, gdcm::VR::DA, "19700101");
  put(d, 0x0010, 0x0040, gdcm::VR::CS, "O");
  if (h.geometry.sliceThickness > 0.0) put(d, 0x0018, 0x0050, gdcm::VR::DS, ds(h.geometry.sliceThickness));
  if (!o.viewPosition.empty()) put(d, 0x0018, 0x5101, gdcm::VR::CS, o.viewPosition);
  if (h.geometry.hasPosition) put(d, 0x0018, 0x5100, gdcm::VR::CS, "HFS");
  put(d, 0x0020, 0x000D, gdcm::VR::UI, h.studyInstanceUid);
  put(d, 0x0020, 0x000E, gdcm::VR::UI, h.seriesInstanceUid);
  put(d, 0x0020, 0x0010, gdcm::VR::SH, "1");
  put(d, 0x0020, 0x0011, gdcm::VR::IS, std::to_string(h.seriesNumber));
  put(d, 0x0020, 0x0013, gdcm::VR::IS, std::to_string(h.instanceNumber));
  if (!o.patientOrientation.empty()) put(d, 0x0020, 0x0020, gdcm::VR::CS, o.patientOrientation);
  const PlaneGeometry& g = h.geometry;
  if (g.hasPosition && !enhanced)
    put(d, 0x0020, 0x0032, gdcm::VR::DS, dsList({g.position[0], g.position[1], g.position[2]}));
  if (g.hasOrientation && !enhanced)
    put(d, 0x0020, 0x0037, gdcm::VR::DS,
        dsList({g.rowDirection[0], g.rowDirection[1], g.rowDirection[2], g.columnDirection[0],
                g.columnDirection[1], g.columnDirection[2]}));
  if (g.hasPosition && !o.frameOfReferenceUid.empty()) {
    put(d, 0x0020, 0x0052, gdcm::VR::UI, o.frameOfReferenceUid);
    put(d, 0x0020, 0x1040, gdcm::VR::LO, "");
  }
  if (h.frames > 1) put(d, 0x0028, 0x0008, gdcm::VR::IS, std::to_string(h.frames));
  putUs(d, 0x0028, 0x0002, image.samples);
  put(d, 0x0028, 0x0004, gdcm::VR::CS, h.photometric);
  if (image.samples == 3) putUs(d, 0x0028, 0x0006, 0);
  putUs(d, 0x0028, 0x0010, h.rows);
  putUs(d, 0x0028, 0x0011, h.columns);
  if (g.hasSpacing && !enhanced) {
    const std::string sp = dsList({g.spacingY, g.spacingX});
    if (h.modality == "DX" || h.modality == "CR") put(d, 0x0018, 0x1164, gdcm::VR::DS, sp);
    put(d, 0x0028, 0x0030, gdcm::VR::DS, sp);
  }
  putUs(d, 0x0028, 0x0100, h.bitsAllocated);
  putUs(d, 0x0028, 0x0101, h.bitsStored);
  putUs(d, 0x0028, 0x0102, h.highBit);
  putUs(d, 0x0028, 0x0103, h.pixelSigned ? 1u : 0u);
  if (h.paddingValue && grey) {
    const auto pv = static_cast<unsigned>(static_cast<std::int64_t>(*h.paddingValue) & 0xFFFF);
    putUs(d, 0x0028, 0x0120, pv, h.pixelSigned ? gdcm::VR::SS : gdcm::VR::US);
  }
  if (h.window && grey) {
    std::string c = ds(h.window->centre);
    std::string w = ds(h.window->width);
    if (!o.extraWindowCentre.empty()) {
      c += "\\" + o.extraWindowCentre;
      w += "\\" + o.extraWindowWidth;
    }
    put(d, 0x0028, 0x1050, gdcm::VR::DS, c);
    put(d, 0x0028, 0x1051, gdcm::VR::DS, w);
    if (!o.windowExplanation.empty()) put(d, 0x0028, 0x1055, gdcm::VR::LO, o.windowExplanation);
  }
  if (enhanced) {
    gdcm::DataSet measures, orientation;
    if (g.hasSpacing) put(measures, 0x0028, 0x0030, gdcm::VR::DS, dsList({g.spacingY, g.spacingX}));
    if (g.sliceThickness > 0.0) put(measures, 0x0018, 0x0050, gdcm::VR::DS, ds(g.sliceThickness));
    put(orientation, 0x0020, 0x0037, gdcm::VR::DS,
        dsList({g.rowDirection[0], g.rowDirection[1], g.rowDirection[2], g.columnDirection[0],
                g.columnDirection[1], g.columnDirection[2]}));
    gdcm::DataSet shared;
    putSequence(shared, 0x0028, 0x9110, {measures});
    putSequence(shared, 0x0020, 0x9116, {orientation});
    std::vector<gdcm::DataSet> frames;
    for (unsigned f = 0; f < h.frames; ++f) {
      gdcm::DataSet position, transform;
      const auto& p = h.framePositions[f];
      put(position, 0x0020, 0x0032, gdcm::VR::DS, dsList({p[0], p[1], p[2]}));
      put(transform, 0x0028, 0x1052, gdcm::VR::DS,
          ds(perFrameRescale ? h.frameRescale[f][1] : h.rescaleIntercept));
      put(transform, 0x0028, 0x1053, gdcm::VR::DS,
          ds(perFrameRescale ? h.frameRescale[f][0] : h.rescaleSlope));
      put(transform, 0x0028, 0x1054, gdcm::VR::LO, h.modality == "CT" ? "HU" : "US");
      gdcm::DataSet item = wrapped(0x0020, 0x9113, position);
      putSequence(item, 0x0028, 0x9145, {transform});
      frames.push_back(std::move(item));
    }
    putSequence(d, 0x5200, 0x9229, {shared});
    putSequence(d, 0x5200, 0x9230, frames);
  } else if (grey && (h.rescaleSlope != 1.0 || h.rescaleIntercept != 0.0 || h.modality == "CT")) {
    put(d, 0x0028, 0x1052, gdcm::VR::DS, ds(h.rescaleIntercept));
    put(d, 0x0028, 0x1053, gdcm::VR::DS, ds(h.rescaleSlope));
    if (h.modality == "CT") put(d, 0x0028, 0x1054, gdcm::VR::LO, "HU");
  }
  if (h.modality == "DX") put(d, 0x0008, 0x0068, gdcm::VR::CS, "FOR PRESENTATION");
  if (h.modality == "RTDOSE" && h.doseGridScaling) putRtDose(d, h);
  gdcm::DataElement pd(gdcm::Tag(0x7FE0, 0x0010));
  pd.SetVR(pixelVr);
  if (pixels.size() % 2 != 0) pixels.push_back('\0');
  pd.SetByteValue(pixels.data(), static_cast<std::uint32_t>(pixels.size()));
  d.Replace(pd);

  StagedFile staged(path);
  writer.SetFileName(staged.tmp().string().c_str());
  bool ok = false;
  try {
    ok = writer.Write();
  } catch (const std::exception&) {
    ok = false;
  }
  if (!ok) return makeError(name + ": GDCM could not write the file");
  return staged.commit();
}

}  // namespace ts::scans
