#include "preflight.hpp"

#include <gdcmDicts.h>
#include <gdcmGlobal.h>
#include <gdcmVR.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <string_view>
#include <system_error>
#include <vector>

namespace ts::scans::detail {
namespace {

constexpr std::uint32_t kUndefined = 0xFFFFFFFFu;
constexpr int kMaxDepth = 24;

std::string hex4(unsigned v) {
  std::array<char, 8> b{};
  std::snprintf(b.data(), b.size(), "%04x", v & 0xFFFFu);
  return b.data();
}
std::string tagName(std::uint16_t g, std::uint16_t e) { return "(" + hex4(g) + "," + hex4(e) + ")"; }

bool isVrChar(unsigned char c) { return c >= 'A' && c <= 'Z'; }

// The VR PS3.6 defines for a public element (GDCM's dictionary), when the
// file's explicit VR does not fit it; nullopt when it fits, or the element is
// private or unknown, or the file says UN. GDCM asserts this fit wherever it
// reads an element as a typed gdcm::Attribute (High Bit as SS, Image
// Orientation as CS aborted it: corpus dicom/high_bit_wrong_vr.dcm,
// iop_as_cs.dcm), so the pre-flight refuses a misfit before GDCM reads it.
std::optional<std::string> dictionaryVrIfMisfit(std::uint16_t group, std::uint16_t element, char a, char b) {
  if (group % 2 == 1) return std::nullopt;
  const gdcm::VR expected =
      gdcm::Global::GetInstance().GetDicts().GetDictEntry(gdcm::Tag(group, element)).GetVR();
  if (expected == gdcm::VR::INVALID) return std::nullopt;
  const char vr[3] = {a, b, '\0'};
  if (expected.Compatible(gdcm::VR(gdcm::VR::GetVRType(vr)))) return std::nullopt;
  return std::string(gdcm::VR::GetVRString(expected));
}

// The VRs of PS3.5 table 6.2-1. GDCM reads any other pair as a VR with a
// 32-bit length, so a walker that read it with a 16-bit one would check a
// different length than GDCM then allocates.
bool isKnownVr(char a, char b) {
  static constexpr std::string_view kVrs =
      "AE AS AT CS DA DS DT FD FL IS LO LT OB OD OF OL OV OW PN SH SL SQ SS ST SV TM UC UI UL UN UR US UT UV";
  for (std::size_t i = 0; i + 1 < kVrs.size(); i += 3)
    if (kVrs[i] == a && kVrs[i + 1] == b) return true;
  return false;
}

bool hasLongLength(char a, char b) {
  const std::string vr{a, b};
  return vr == "OB" || vr == "OD" || vr == "OF" || vr == "OL" || vr == "OV" || vr == "OW" || vr == "SQ" ||
         vr == "SV" || vr == "UC" || vr == "UN" || vr == "UR" || vr == "UT" || vr == "UV";
}

struct Syntax {
  bool explicitVr = true;
  bool bigEndian = false;
};

class Walker {
 public:
  Walker(std::istream& in, std::uint64_t size) : in_(in), size_(size) {}

  std::uint64_t pos = 0;
  std::string error;
  PreflightInfo* info = nullptr;

  // Reads through a 64 KiB window: one system call per window, not per
  // element; values that are skipped (Pixel Data) are never read.
  bool read(void* dst, std::size_t n) {
    if (pos + n > size_) return false;
    if (pos < windowStart_ || pos + n > windowStart_ + window_.size()) {
      const std::uint64_t len = std::min<std::uint64_t>(kWindow, size_ - pos);
      if (len < n) return false;
      window_.resize(static_cast<std::size_t>(len));
      in_.clear();
      in_.seekg(static_cast<std::streamoff>(pos));
      in_.read(window_.data(), static_cast<std::streamsize>(len));
      if (!in_) {
        window_.clear();
        return false;
      }
      windowStart_ = pos;
    }
    std::memcpy(dst, window_.data() + (pos - windowStart_), n);
    pos += n;
    return true;
  }
  bool fail(std::string why) {
    if (error.empty()) error = std::move(why);
    return false;
  }

  std::uint16_t u16(const unsigned char* p, bool be) const {
    return be ? static_cast<std::uint16_t>((p[0] << 8) | p[1])
              : static_cast<std::uint16_t>(p[0] | (p[1] << 8));
  }
  std::uint32_t u32(const unsigned char* p, bool be) const {
    return be ? (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3]
              : std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16) |
                    (std::uint32_t{p[3]} << 24);
  }

  // Walks elements until `end` (defined length) or a delimiter item (undefined).
  // `stopAtMetaEnd`: only group 0002 (the meta header), then return.
  bool walk(Syntax sx, std::uint64_t end, bool undefinedLength, int depth, bool metaOnly) {
    if (depth > kMaxDepth) return fail("sequences nested deeper than " + std::to_string(kMaxDepth));
    // PS3.5 7.1: the elements of a data set (or of an item) ascend by tag, each
    // at most once. GDCM assumes it: Debian's GDCM 3.0 aborts in its pixmap
    // reader on some files that break it (tests/fuzz/corpus/dicom/out_of_order.dcm).
    std::optional<std::uint32_t> previousTag;
    while (pos < end) {
      const std::uint64_t start = pos;
      std::array<unsigned char, 8> h{};
      if (!read(h.data(), 4))
        return fail("truncated: file ends inside the element header at byte " + std::to_string(start));
      // Item tags are always little-endian in LE syntaxes, big in BE.
      const std::uint16_t g = u16(h.data(), sx.bigEndian);
      const std::uint16_t e = u16(h.data() + 2, sx.bigEndian);
      if (metaOnly && g != 0x0002) {
        pos = start;
        return true;
      }
      if (g == 0xFFFE) {
        std::array<unsigned char, 4> l{};
        if (!read(l.data(), 4))
          return fail("truncated: file ends inside an item header at byte " + std::to_string(start));
        if (e == 0xE00D) {  // item delimiter
          if (undefinedLength) return true;
          return fail("unexpected item delimiter at byte " + std::to_string(start));
        }
        return fail("unexpected item tag " + tagName(g, e) + " at byte " + std::to_string(start));
      }
      const std::uint32_t tag = (std::uint32_t{g} << 16) | e;
      if (previousTag && tag <= *previousTag)
        return fail("element " + tagName(g, e) + " at byte " + std::to_string(start) +
                    (tag == *previousTag
                         ? " repeats"
                         : " follows " + tagName(static_cast<std::uint16_t>(*previousTag >> 16),
                                                 static_cast<std::uint16_t>(*previousTag & 0xFFFFu))) +
                    " (data elements must ascend by tag, each at most once: PS3.5 7.1)");
      previousTag = tag;
      std::uint32_t len = 0;
      bool sequence = false;
      bool unknownVr = false;
      if (sx.explicitVr || g == 0x0002) {
        if (!read(h.data() + 4, 2)) return fail("truncated: file ends inside element " + tagName(g, e));
        const char a = static_cast<char>(h[4]);
        const char b = static_cast<char>(h[5]);
        if (!isVrChar(h[4]) || !isVrChar(h[5]))
          return fail("element " + tagName(g, e) + " at byte " + std::to_string(start) +
                      " has no valid VR (corrupt or not DICOM)");
        if (!isKnownVr(a, b))
          return fail("element " + tagName(g, e) + " at byte " + std::to_string(start) +
                      " has the unknown VR '" + std::string{a, b} + "' (corrupt or not DICOM)");
        if (hasLongLength(a, b)) {
          std::array<unsigned char, 6> l{};
          if (!read(l.data(), 6)) return fail("truncated: file ends inside element " + tagName(g, e));
          len = u32(l.data() + 2, sx.bigEndian);
        } else {
          std::array<unsigned char, 2> l{};
          if (!read(l.data(), 2)) return fail("truncated: file ends inside element " + tagName(g, e));
          len = u16(l.data(), sx.bigEndian);
        }
        if (const auto expected = dictionaryVrIfMisfit(g, e, a, b))
          return fail("element " + tagName(g, e) + " at byte " + std::to_string(start) + " has the VR '" +
                      std::string{a, b} + "', not " + *expected + " (PS3.6; corrupt)");
        sequence = (a == 'S' && b == 'Q');
        unknownVr = (a == 'U' && b == 'N');
      } else {
        std::array<unsigned char, 4> l{};
        if (!read(l.data(), 4)) return fail("truncated: file ends inside element " + tagName(g, e));
        len = u32(l.data(), sx.bigEndian);
      }
      const bool pixelData = (g == 0x7FE0 && e == 0x0010);
      if (info != nullptr && depth == 0) {
        info->hasNumberOfFrames = info->hasNumberOfFrames || (g == 0x0028 && e == 0x0008);
        info->hasGridFrameOffsetVector = info->hasGridFrameOffsetVector || (g == 0x3004 && e == 0x000C);
        info->hasRescaleIntercept = info->hasRescaleIntercept || (g == 0x0028 && e == 0x1052);
        info->hasRescaleSlope = info->hasRescaleSlope || (g == 0x0028 && e == 0x1053);
      }
      if (len == kUndefined) {
        Syntax inner = sx;
        if (unknownVr) inner = Syntax{false, false};  // PS3.5 6.2.2: UN of undefined length is implicit LE
        if (pixelData) {
          if (!walkFragments(sx)) return false;
          if (info != nullptr && depth == 0) {
            info->hasPixelData = true;
            info->pixelDataEncapsulated = true;
          }
        } else if (!walkSequence(inner, depth)) {
          return false;
        }
        continue;
      }
      if (len > end - pos) {
        return fail("element " + tagName(g, e) + " declares " + std::to_string(len) + " bytes at byte " +
                    std::to_string(start) + ", but only " + std::to_string(end - pos) +
                    " remain (truncated or corrupt length)");
      }
      if (pixelData && info != nullptr && depth == 0) {
        info->hasPixelData = true;
        info->pixelDataLength = len;
      }
      if (g == 0x0002 && e == 0x0010 && info != nullptr && len < 128) {
        std::string uid(len, '\0');
        if (!read(uid.data(), len)) return fail("truncated transfer syntax UID");
        while (!uid.empty() && (uid.back() == '\0' || uid.back() == ' ')) uid.pop_back();
        info->transferSyntaxUid = uid;
        continue;
      }
      if (sequence && len > 0) {
        const std::uint64_t seqEnd = pos + len;
        if (!walkItems(sx, seqEnd, false, depth)) return false;
        pos = seqEnd;
        continue;
      }
      pos += len;
    }
    if (undefinedLength) return fail("truncated: file ends inside an item of undefined length");
    if (pos > end) return fail("element runs past the end of its container at byte " + std::to_string(end));
    return true;
  }

  // Items of a sequence until `end` (defined) or the sequence delimiter.
  bool walkItems(Syntax sx, std::uint64_t end, bool undefinedLength, int depth) {
    while (pos < end) {
      const std::uint64_t start = pos;
      std::array<unsigned char, 8> h{};
      if (!read(h.data(), 8))
        return fail("truncated: file ends inside a sequence at byte " + std::to_string(start));
      const std::uint16_t g = u16(h.data(), sx.bigEndian);
      const std::uint16_t e = u16(h.data() + 2, sx.bigEndian);
      const std::uint32_t len = u32(h.data() + 4, sx.bigEndian);
      if (g != 0xFFFE)
        return fail("expected an item in a sequence at byte " + std::to_string(start) + ", found " +
                    tagName(g, e));
      if (e == 0xE0DD) {
        if (undefinedLength) return true;
        return fail("unexpected sequence delimiter at byte " + std::to_string(start));
      }
      if (e != 0xE000)
        return fail("unexpected item tag " + tagName(g, e) + " at byte " + std::to_string(start));
      if (len == kUndefined) {
        if (!walk(sx, end, true, depth + 1, false)) return false;
        continue;
      }
      if (len > end - pos)
        return fail("item at byte " + std::to_string(start) + " declares " + std::to_string(len) +
                    " bytes, but only " + std::to_string(end - pos) + " remain");
      const std::uint64_t itemEnd = pos + len;
      if (!walk(sx, itemEnd, false, depth + 1, false)) return false;
      pos = itemEnd;
    }
    if (undefinedLength) return fail("truncated: file ends inside a sequence of undefined length");
    return true;
  }

  bool walkSequence(Syntax sx, int depth) { return walkItems(sx, size_, true, depth); }

  // Encapsulated Pixel Data: items with defined lengths, then the delimiter.
  bool walkFragments(Syntax sx) {
    for (;;) {
      const std::uint64_t start = pos;
      std::array<unsigned char, 8> h{};
      if (!read(h.data(), 8))
        return fail("truncated: file ends inside encapsulated Pixel Data at byte " + std::to_string(start));
      const std::uint16_t g = u16(h.data(), sx.bigEndian);
      const std::uint16_t e = u16(h.data() + 2, sx.bigEndian);
      const std::uint32_t len = u32(h.data() + 4, sx.bigEndian);
      if (g != 0xFFFE)
        return fail("corrupt encapsulated Pixel Data: expected a fragment at byte " + std::to_string(start));
      if (e == 0xE0DD) return true;
      if (e != 0xE000 || len == kUndefined)
        return fail("corrupt encapsulated Pixel Data at byte " + std::to_string(start));
      if (len > size_ - pos)
        return fail("Pixel Data fragment at byte " + std::to_string(start) + " declares " +
                    std::to_string(len) + " bytes, but only " + std::to_string(size_ - pos) +
                    " remain (truncated)");
      pos += len;
    }
  }

 private:
  static constexpr std::uint64_t kWindow = std::uint64_t{64} * 1024;
  std::istream& in_;
  std::uint64_t size_;
  std::vector<char> window_;
  std::uint64_t windowStart_ = 0;
};

}  // namespace

Result<PreflightInfo> preflight(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return makeError("no such file");
  if (!std::filesystem::is_regular_file(path, ec)) return makeError("not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return makeError("cannot get file size: " + ec.message());
  if (size == 0) return makeError("empty file (0 bytes)");
  std::ifstream in(path, std::ios::binary);
  if (!in) return makeError("cannot open for reading");

  PreflightInfo info;
  info.fileSize = size;
  Walker w(in, size);
  w.info = &info;

  std::array<unsigned char, 132> head{};
  const std::size_t headLen = size >= 132 ? 132 : static_cast<std::size_t>(size);
  in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(headLen));
  if (!in) return makeError("cannot read the file");
  if (headLen == 132 && head[128] == 'D' && head[129] == 'I' && head[130] == 'C' && head[131] == 'M') {
    info.hasPreamble = true;
    w.pos = 132;
  } else {
    // No preamble: the first element must be a plausible tag (group 0002 meta
    // or a dataset group 0008.. in little or big endian).
    if (headLen < 8) return makeError("not a DICOM file (too short, no DICM marker)");
    const unsigned gl = head[0] | (head[1] << 8);
    const unsigned gb = (head[0] << 8) | head[1];
    const bool plausibleLe = (gl == 0x0002 || gl == 0x0008) && head[2] <= 0x20 && head[3] == 0;
    const bool plausibleBe = gb == 0x0008 && head[2] == 0;
    if (!plausibleLe && !plausibleBe)
      return makeError("not a DICOM file (no DICM marker and no recognisable first element)");
    w.pos = 0;
    if (plausibleBe && !plausibleLe) {
      // Raw big-endian dataset without meta: explicit VR if the VR bytes look like letters.
      Syntax sx{isVrChar(head[4]) && isVrChar(head[5]), true};
      if (!w.walk(sx, size, false, 0, false)) return makeError(w.error);
      return info;
    }
  }
  // Meta header (group 0002, explicit VR little endian) when present.
  std::array<unsigned char, 2> g2{};
  in.clear();
  in.seekg(static_cast<std::streamoff>(w.pos));
  in.read(reinterpret_cast<char*>(g2.data()), 2);
  if (in && g2[0] == 0x02 && g2[1] == 0x00) {
    info.hasMeta = true;
    if (!w.walk(Syntax{true, false}, size, false, 0, true)) return makeError("file meta header: " + w.error);
  }
  const std::string& ts = info.transferSyntaxUid;
  Syntax sx{true, false};
  if (ts == "1.2.840.10008.1.2") {
    sx.explicitVr = false;
  } else if (ts == "1.2.840.10008.1.2.2") {
    sx.bigEndian = true;
  } else if (ts == "1.2.840.10008.1.2.1.99") {
    info.deflated = true;  // cannot be walked without inflating; GDCM inflates with zlib
    return info;
  } else if (ts.empty()) {
    // No meta: guess explicit/implicit from the first element's VR bytes.
    std::array<unsigned char, 6> e{};
    in.clear();
    in.seekg(static_cast<std::streamoff>(w.pos));
    in.read(reinterpret_cast<char*>(e.data()), 6);
    if (!in) return makeError("truncated: no data elements after the meta header");
    sx.explicitVr = isVrChar(e[4]) && isVrChar(e[5]);
  }
  if (w.pos >= size) return makeError("no data set after the file meta header");
  if (!w.walk(sx, size, false, 0, false)) return makeError(w.error);
  return info;
}

}  // namespace ts::scans::detail
