// Decoding one DICOM image to modality values / RGB (see docs/SCANS.md).
#include "scans/scan_image.hpp"

#include <gdcmImage.h>
#include <gdcmImageApplyLookupTable.h>
#include <gdcmImageReader.h>
#include <gdcmReader.h>
#include <gdcmWriter.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <span>

#include "core/library_output.hpp"
#include "core/log.hpp"
#include "gdcm_support.hpp"
#include "preflight.hpp"
#include "scan_header_parse.hpp"
#include "scan_image_decode.hpp"
#include "stored_samples.hpp"

namespace ts::scans {
namespace {

bool isSubsampled422(const std::string& pi) { return pi == "YBR_FULL_422" || pi == "YBR_PARTIAL_422"; }

std::uint64_t storedBytes(const ScanHeader& h) {
  std::uint64_t samples = std::uint64_t{h.rows} * h.columns * h.frames * h.samplesPerPixel;
  if (isSubsampled422(h.photometric)) samples = std::uint64_t{h.rows} * h.columns * h.frames * 2;
  return (samples * h.bitsAllocated + 7) / 8;
}

}  // namespace

namespace detail {
unsigned OpenedImage::outputSamples() const { return header.isColour() ? 3u : 1u; }
}  // namespace detail

namespace {

float clampToFloat(double v) { return static_cast<float>(v); }

void ybrToRgb(float* v, std::size_t n, bool partial, double maxValue) {
  const double half = (maxValue + 1.0) / 2.0;
  for (std::size_t i = 0; i + 2 < n; i += 3) {
    double y = v[i], cb = v[i + 1] - half, cr = v[i + 2] - half;
    double r = 0, g = 0, b = 0;
    if (partial) {  // PS3.3 C.7.6.3.1.2, YBR_PARTIAL (ITU-R BT.601 studio range)
      const double s = maxValue / 255.0;
      y = (y - 16.0 * s) * (255.0 / 219.0);
      cb *= 255.0 / 224.0;
      cr *= 255.0 / 224.0;
    }
    r = y + 1.402 * cr;
    g = y - 0.344136 * cb - 0.714136 * cr;
    b = y + 1.772 * cb;
    v[i] = static_cast<float>(std::clamp(std::round(r), 0.0, maxValue));
    v[i + 1] = static_cast<float>(std::clamp(std::round(g), 0.0, maxValue));
    v[i + 2] = static_cast<float>(std::clamp(std::round(b), 0.0, maxValue));
  }
}

}  // namespace

ValueStats computeStats(const ScanImage& image) {
  ValueStats s;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  double sum = 0.0;
  const std::size_t spp = image.samples;
  const std::size_t pixels = spp == 0 ? 0 : image.values.size() / spp;
  for (std::size_t p = 0; p < pixels; ++p) {
    if (image.isPadding(p)) continue;
    for (std::size_t c = 0; c < spp; ++c) {
      const double v = image.values[p * spp + c];
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      sum += v;
      ++s.count;
    }
  }
  if (s.count > 0) {
    s.min = lo;
    s.max = hi;
    s.mean = sum / static_cast<double>(s.count);
  }
  return s;
}

Window defaultWindow(const ScanImage& image) {
  if (image.header.window) return *image.header.window;
  if (image.header.voiLut && !image.header.voiLut->data.empty()) {
    const auto n = static_cast<double>(image.header.voiLut->data.size());
    return Window{image.header.voiLut->firstMapped + n / 2.0, n};
  }
  const ValueStats s = computeStats(image);
  return Window{(s.min + s.max) / 2.0, std::max(1.0, s.max - s.min + 1.0)};
}

namespace detail {
namespace {

// GDCM's image reader aborts (assertions in ImageHelper) on two omissions that other
// readers fill with the standard's meaning: a Grid Frame Offset Vector without Number of
// Frames (single-frame RT dose grids of real planning systems; one frame), and a Rescale
// Intercept without its Rescale Slope (slope 1, the identity our header takes too; PS3.3
// C.11.1.1.2). The reader then reads an in-memory copy holding the missing elements.
struct MissingDefaults {
  bool numberOfFrames = false;
  bool rescaleSlope = false;
  [[nodiscard]] bool any() const { return numberOfFrames || rescaleSlope; }
};

MissingDefaults missingDefaults(const PreflightInfo& pre) {
  return {pre.hasGridFrameOffsetVector && !pre.hasNumberOfFrames,
          pre.hasRescaleIntercept && !pre.hasRescaleSlope};
}

Status readWithDefaults(OpenedImage& o, const std::string& name, const MissingDefaults& missing) {
  gdcm::Reader whole;
  whole.SetFileName(name.c_str());
  if (!whole.Read()) return makeError("not a readable DICOM file (GDCM could not parse it)");
  auto put = [&](std::uint16_t element, gdcm::VR vr) {
    gdcm::DataElement de(gdcm::Tag(0x0028, element));
    de.SetVR(vr);
    de.SetByteValue("1 ", 2);
    whole.GetFile().GetDataSet().Replace(de);
  };
  if (missing.numberOfFrames) put(0x0008, gdcm::VR::IS);
  if (missing.rescaleSlope) put(0x1053, gdcm::VR::DS);
  o.repaired = std::make_unique<std::stringstream>();
  gdcm::Writer copy;
  copy.CheckFileMetaInformationOff();  // the header as read: regenerating it asserts on odd group lengths
  copy.SetStream(*o.repaired);
  copy.SetFile(whole.GetFile());
  if (!copy.Write()) return makeError("cannot prepare a copy with the missing defaults");
  o.reader->SetStream(*o.repaired);
  return {};
}

}  // namespace

Result<OpenedImage> openImage(const std::filesystem::path& path) {
  quietGdcm();
  const std::string name = path.string();
  auto fail = [&](const std::string& why) -> Result<OpenedImage> { return makeError(name + ": " + why); };

  auto pre = preflight(path);
  if (!pre) return fail(pre.message());
  // GDCM's pixmap reader asserts on Image Pixel values it cannot hold (Samples
  // per Pixel above 4, ...): the header is validated before it runs. A
  // non-image is named here (RT plan, SR, ...).
  if (auto checked = readHeaderAfterPreflight(path, *pre); !checked) return makeError(checked.message());
  if (!pre->deflated && !pre->hasPixelData) return fail("not an image: no Pixel Data");
  OpenedImage o;
  o.pre = *pre;
  o.reader = std::make_unique<gdcm::ImageReader>();
  // The codecs (libjpeg, OpenJPEG) print to stderr while GDCM reads the image's header.
  LibraryOutputToLog codecOutput(name);
  bool readOk = false;
  try {
    if (const MissingDefaults missing = missingDefaults(*pre); missing.any()) {
      if (auto st = readWithDefaults(o, name, missing); !st) return fail(st.message());
    } else {
      o.reader->SetFileName(name.c_str());
    }
    readOk = o.reader->Read();
  } catch (const std::exception& e) {
    return fail(std::string("GDCM failed to read the file (") + e.what() + ")");
  }
  const gdcm::File& file = o.reader->GetFile();
  auto headerResult =
      headerFromFile(file, path, file.GetDataSet().FindDataElement(gdcm::Tag(0x7FE0, 0x0010)));
  if (!headerResult) return fail(headerResult.message());
  if (!readOk) return fail("GDCM could not read the image (unsupported or corrupt Image Pixel module)");
  o.header = std::move(headerResult.value());
  const ScanHeader& h = o.header;

  // Sizes first, before any allocation.
  const std::uint64_t pixels = std::uint64_t{h.rows} * h.columns * h.frames;
  if (pixels * o.outputSamples() * sizeof(float) > kMaxDecodedBytes)
    return fail("image of " + std::to_string(h.rows) + "×" + std::to_string(h.columns) + "×" +
                std::to_string(h.frames) + " pixels exceeds the 2 GiB limit");
  const gdcm::TransferSyntax ts = o.reader->GetImage().GetTransferSyntax();
  if (!ts.IsEncapsulated() && !pre->deflated) {
    // Longer is accepted (trailing padding, as other readers do); shorter is not.
    const std::uint64_t need = storedBytes(h);
    const std::uint64_t have = pre->pixelDataLength;
    if (have > need + (need % 2))
      ts::log::debug(name + ": Pixel Data has " + std::to_string(have - need) + " bytes beyond the " +
                     std::to_string(need) + " the image needs (trailing padding, ignored)");
    if (have < need) {
      return fail("Pixel Data is " + std::to_string(have) +
                  " bytes, Rows×Columns×Frames×SamplesPerPixel×BitsAllocated (" + std::to_string(h.rows) +
                  "×" + std::to_string(h.columns) + "×" + std::to_string(h.frames) + "×" +
                  std::to_string(h.samplesPerPixel) + "×" + std::to_string(h.bitsAllocated) + ") needs " +
                  std::to_string(need));
    }
  }
  return o;
}

Status decodeInto(OpenedImage& o, float* values, std::uint8_t* padding, DecodeInfo& info) {
  const ScanHeader& h = o.header;
  const std::string name = h.path.string();
  auto fail = [&](const std::string& why) -> Status { return makeError(name + ": " + why); };
  const gdcm::Image& image = o.reader->GetImage();
  const gdcm::TransferSyntax ts = image.GetTransferSyntax();
  LibraryOutputToLog codecOutput(name);  // libjpeg's and OpenJPEG's own messages

  // An encapsulated transfer syntax is decoded by Image::GetBuffer itself
  // (Bitmap::GetBufferInternal runs the codec, output in host order).
  // gdcm::ImageChangeTransferSyntax is not used: its Change() is GetBuffer
  // plus a raw copy, and leaks the gdcm::ByteValue it allocates when the codec
  // fails (GDCM 3.0.21, e.g. RLE Lossless with native Pixel Data:
  // tests/fuzz/corpus/dicom/rle_native_pixel_data.dcm).
  bool paletteApplied = false;
  const std::string syntaxName = h.transferSyntaxName.empty() ? h.transferSyntaxUid : h.transferSyntaxName;
  // GDCM's codecs trust the image's layout (its Photometric Interpretation
  // can imply 3 samples where the file says 1): it must be the header's,
  // and native Pixel Data must hold it, before GDCM decodes anything.
  auto checkLayout = [&](const gdcm::Image& im, unsigned expectedSamples) -> Status {
    const gdcm::PixelFormat f = im.GetPixelFormat();
    if (f.GetSamplesPerPixel() != expectedSamples)
      return fail("GDCM reads the image as " + std::to_string(f.GetSamplesPerPixel()) +
                  " samples per pixel, expected " + std::to_string(expectedSamples));
    if (f.GetBitsAllocated() != h.bitsAllocated)
      return fail("GDCM reads Bits Allocated " + std::to_string(f.GetBitsAllocated()) + ", the header " +
                  std::to_string(h.bitsAllocated));
    const unsigned frames = im.GetNumberOfDimensions() >= 3 ? im.GetDimension(2) : 1u;
    if (im.GetDimension(0) != h.columns || im.GetDimension(1) != h.rows || frames != h.frames)
      return fail("decoded image size does not match Rows/Columns/Number of Frames");
    if (!im.GetTransferSyntax().IsEncapsulated() && !paletteApplied) {
      // GDCM's raw codec copies GetBufferLength() bytes (two thirds of it
      // for YBR_FULL_422, which it expands) without checking the input's.
      std::uint64_t need = im.GetBufferLength();
      if (im.GetPhotometricInterpretation() == gdcm::PhotometricInterpretation::YBR_FULL_422)
        need = need / 3 * 2;
      const gdcm::ByteValue* bv = im.GetDataElement().GetByteValue();
      const std::uint64_t have = bv == nullptr ? 0u : std::uint64_t{bv->GetLength()};
      if (have < need)
        return fail("Pixel Data is " + std::to_string(have) + " bytes, GDCM's layout of the image needs " +
                    std::to_string(need));
    }
    return {};
  };
  thread_local std::vector<char> buffer;  // one scratch buffer per thread, reused across files
  unsigned long decodedLength = 0;        // bytes of `buffer` GDCM wrote
  auto decodeBuffer = [&](const gdcm::Image& from) -> Status {
    const unsigned long length = from.GetBufferLength();
    if (length > kMaxDecodedBytes) return fail("decoded Pixel Data exceeds the 2 GiB limit");
    if (buffer.size() < length) buffer.resize(length);
    bool got = false;
    try {
      got = from.GetBuffer(buffer.data());
    } catch (const std::exception& e) {
      return fail(std::string("decoding failed (") + e.what() + ")");
    }
    decodedLength = length;
    if (got) return {};
    if (from.GetTransferSyntax().IsEncapsulated())
      return fail("cannot decode transfer syntax " + syntaxName +
                  " (unsupported or corrupt compressed data)");
    return fail("decoding the Pixel Data failed (corrupt or truncated data)");
  };
  const bool paletteColour =
      image.GetPhotometricInterpretation() == gdcm::PhotometricInterpretation::PALETTE_COLOR;
  if (auto st = checkLayout(image, paletteColour ? 1u : o.outputSamples()); !st) return st;
  if (auto st = decodeBuffer(image); !st) return st;
  const gdcm::Image* decoded = &image;
  // ImageApplyLookupTable decodes its input again and ignores a failure; the
  // decoding above has succeeded, so the same decoding inside it does too.
  // It rewrites the reader's image in place (RGB, little endian).
  gdcm::ImageApplyLookupTable palette;
  if (paletteColour) {
    palette.SetInput(image);
    if (!palette.Apply()) return fail("cannot apply the palette colour lookup table");
    paletteApplied = true;
    decoded = &palette.GetOutput();
    if (auto st = checkLayout(*decoded, o.outputSamples()); !st) return st;
    if (auto st = decodeBuffer(*decoded); !st) return st;
  }
  // A codec may correct the pixel format while decoding (GDCM does for
  // 12-bit JPEG): the buffer holds what the layout before it asked for.
  if (auto st = checkLayout(*decoded, o.outputSamples()); !st) return st;
  if (decoded->GetBufferLength() != decodedLength)
    return fail("decoded Pixel Data is " + std::to_string(decoded->GetBufferLength()) +
                " bytes after decoding, " + std::to_string(decodedLength) + " before");

  const gdcm::PixelFormat pf = decoded->GetPixelFormat();
  const unsigned spp = pf.GetSamplesPerPixel();
  const std::uint64_t pixels = std::uint64_t{h.rows} * h.columns * h.frames;
  const std::uint64_t samples = pixels * spp;
  const std::uint64_t needBytes = (samples * pf.GetBitsAllocated() + 7) / 8;
  const unsigned long bufLen = decodedLength;
  if (bufLen < needBytes)
    return fail("decoded Pixel Data is " + std::to_string(bufLen) + " bytes, image needs " +
                std::to_string(needBytes));
  // The file's own native buffer is in GDCM's order for the file's transfer
  // syntax; a codec's or the palette's output is in host (little endian) order.
  const gdcm::TransferSyntax bufferSyntax =
      paletteColour ? gdcm::TransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian) : ts;
  const gdcm::DataSet& ds = o.reader->GetFile().GetDataSet();
  const gdcm::VR pixelVr = ds.FindDataElement(gdcm::Tag(0x7FE0, 0x0010))
                               ? ds.GetDataElement(gdcm::Tag(0x7FE0, 0x0010)).GetVR()
                               : gdcm::VR(gdcm::VR::OB);
  // GDCM reads an absent High Bit as 0; the header's (Bits Stored − 1 by
  // default) was validated. A layout that would shift samples by a negative
  // count is refused rather than decoded.
  const unsigned highBit = pf.GetHighBit() + 1u >= pf.GetBitsStored() ? pf.GetHighBit() : h.highBit;
  if (pf.GetBitsStored() == 0 || pf.GetBitsStored() > pf.GetBitsAllocated() ||
      highBit >= pf.GetBitsAllocated() || highBit + 1u < pf.GetBitsStored())
    return fail("Bits Stored " + std::to_string(pf.GetBitsStored()) + " / High Bit " +
                std::to_string(highBit) + " inconsistent with Bits Allocated " +
                std::to_string(pf.GetBitsAllocated()));
  const detail::StoredSamples stored = detail::hostOrderSamples(
      std::span<char>(buffer.data(), bufLen), bufferSyntax, pixelVr,
      {pf.GetBitsAllocated(), pf.GetBitsStored(), highBit, pf.GetPixelRepresentation() == 1});
  info.samples = spp;
  info.sampleBits = pf.GetBitsStored();
  info.anyPadding = false;
  const std::size_t perFrame = static_cast<std::size_t>(h.rows) * h.columns;
  const bool planar = spp == 3 && decoded->GetPlanarConfiguration() == 1;
  const bool grey = spp == 1;
  const double scale = grey ? h.valueScale() : 1.0;
  const double slopeAll = grey ? h.rescaleSlope * scale : 1.0;
  const double interceptAll = grey ? h.rescaleIntercept * scale : 0.0;
  const bool padded = grey && h.paddingValue.has_value() && padding != nullptr;
  double padLo = 0, padHi = 0;
  if (padded) {
    padLo = std::min(*h.paddingValue, h.paddingRangeLimit.value_or(*h.paddingValue));
    padHi = std::max(*h.paddingValue, h.paddingRangeLimit.value_or(*h.paddingValue));
  }
  const unsigned ba = pf.GetBitsAllocated();
  // Enhanced multi-frame: each frame's own Rescale Slope/Intercept when the file gives them.
  const bool perFrameRescale = grey && h.frameRescale.size() == h.frames;
  if (grey && !padded && ba == 16 && stored.shift() == 0 && !perFrameRescale) {
    // Fast path for the common 16-bit grey case.
    for (std::size_t i = 0; i < pixels; ++i) values[i] = clampToFloat(stored[i] * slopeAll + interceptAll);
  } else {
    for (std::size_t f = 0; f < h.frames; ++f) {
      const double slope = perFrameRescale ? h.frameRescale[f][0] * scale : slopeAll;
      const double intercept = perFrameRescale ? h.frameRescale[f][1] * scale : interceptAll;
      for (std::size_t p = 0; p < perFrame; ++p) {
        bool isPad = false;
        for (std::size_t c = 0; c < spp; ++c) {
          const std::size_t src = planar ? f * perFrame * 3 + c * perFrame + p : (f * perFrame + p) * spp + c;
          const double value = stored[src];
          if (padded && value >= padLo && value <= padHi) isPad = true;
          values[(f * perFrame + p) * spp + c] = clampToFloat(value * slope + intercept);
        }
        if (padded) {
          padding[f * perFrame + p] = isPad ? 1 : 0;
          info.anyPadding = info.anyPadding || isPad;
        }
      }
    }
  }
  const auto pi = decoded->GetPhotometricInterpretation();
  if (spp == 3 && (pi == gdcm::PhotometricInterpretation::YBR_FULL ||
                   pi == gdcm::PhotometricInterpretation::YBR_FULL_422 ||
                   pi == gdcm::PhotometricInterpretation::YBR_PARTIAL_422 ||
                   pi == gdcm::PhotometricInterpretation::YBR_PARTIAL_420)) {
    const bool partial = pi == gdcm::PhotometricInterpretation::YBR_PARTIAL_422 ||
                         pi == gdcm::PhotometricInterpretation::YBR_PARTIAL_420;
    ybrToRgb(values, static_cast<std::size_t>(samples), partial,
             std::ldexp(1.0, static_cast<int>(pf.GetBitsStored())) - 1.0);
  }
  ts::log::debug("read " + h.sopInstanceUid + " (" + std::to_string(h.columns) + "x" +
                 std::to_string(h.rows) + "x" + std::to_string(h.frames) + ")");
  return {};
}

}  // namespace detail

Result<ScanImage> readScanImage(const std::filesystem::path& path) {
  auto opened = detail::openImage(path);
  if (!opened) return opened.error();
  ScanImage out;
  const std::size_t pixels =
      static_cast<std::size_t>(opened->header.rows) * opened->header.columns * opened->header.frames;
  out.values.resize(pixels * opened->outputSamples());
  const bool mayPad = opened->outputSamples() == 1 && opened->header.paddingValue.has_value();
  if (mayPad) out.padding.assign(pixels, 0);
  detail::DecodeInfo info;
  if (auto st = detail::decodeInto(*opened, out.values.data(), mayPad ? out.padding.data() : nullptr, info);
      !st)
    return st.error();
  out.samples = info.samples;
  out.sampleBits = info.sampleBits;
  out.header = std::move(opened->header);
  return out;
}

}  // namespace ts::scans
