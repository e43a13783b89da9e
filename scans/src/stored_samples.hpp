#pragma once
// Native (uncompressed) Pixel Data samples: from the bytes GDCM holds to host
// byte order and stored values, for every transfer syntax, Bits Allocated,
// Pixel Representation and Samples per Pixel (docs/SCANS.md "Byte order").
#include <gdcmTransferSyntax.h>
#include <gdcmVR.h>

#include <cstdint>
#include <cstring>
#include <span>

namespace ts::scans::detail {

// GDCM's reader swaps a big-endian value in units of its VR's size (OW:
// 16-bit words, OB: none) and its writer swaps back the same way. A sample
// wider than that unit (32-bit samples in OW, 16-bit in OB) is, in the file,
// one big-endian value of its full width (PS3.5 7.3, as the public test
// corpora and pydicom write it), so GDCM's buffer holds its units in file
// order. This reverses the order of the units inside every `sampleBytes`
// sample of `bytes`; samples no wider than the unit are left alone. It is its
// own inverse: it maps GDCM's buffer to host order when reading and host
// order to what GDCM must be given when writing.
void reorderWideBigEndianSamples(std::span<char> bytes, unsigned vrUnitBytes, unsigned sampleBytes);

// Bytes per unit GDCM swaps a value of this VR in (OB 1, OW 2, OL 4).
unsigned vrUnitBytes(gdcm::VR vr);

// How one stored sample is laid out (PS3.3 C.7.6.3.1 Image Pixel module).
struct SampleLayout {
  unsigned bitsAllocated = 16;  // 1, 8, 16 or 32
  unsigned bitsStored = 16;
  unsigned highBit = 15;
  bool isSigned = false;  // Pixel Representation 1: two's complement
};

// Stored values of a host-order sample buffer: each sample masked to Bits
// Stored at High Bit and sign-extended. Samples are indexed in buffer order
// (interleaved or planar as the file has them).
class StoredSamples {
 public:
  StoredSamples(const char* hostOrder, const SampleLayout& layout);

  [[nodiscard]] double operator[](std::size_t i) const { return decode(raw(i)); }
  // The raw Bits Allocated wide sample i, before masking.
  [[nodiscard]] std::uint32_t raw(std::size_t i) const {
    switch (bitsAllocated_) {
      case 1:
        return (static_cast<unsigned char>(bytes_[i / 8]) >> (i % 8)) & 1u;
      case 8:
        return static_cast<unsigned char>(bytes_[i]);
      case 16: {
        std::uint16_t v;
        std::memcpy(&v, bytes_ + 2 * i, 2);
        return v;
      }
      default: {
        std::uint32_t v;
        std::memcpy(&v, bytes_ + 4 * i, 4);
        return v;
      }
    }
  }
  [[nodiscard]] double decode(std::uint32_t raw) const {
    const std::uint32_t v = (raw >> shift_) & mask_;
    if (!isSigned_) return static_cast<double>(v);
    if (bitsStored_ == 32) return static_cast<double>(static_cast<std::int32_t>(v));
    if ((v & (1u << (bitsStored_ - 1))) != 0)
      return static_cast<double>(static_cast<std::int64_t>(v) - (std::int64_t{1} << bitsStored_));
    return static_cast<double>(v);
  }
  [[nodiscard]] unsigned shift() const { return shift_; }

 private:
  const char* bytes_;
  unsigned bitsAllocated_;
  unsigned bitsStored_;
  unsigned shift_;
  bool isSigned_;
  std::uint32_t mask_;
};

// Puts the buffer GDCM's gdcm::Image::GetBuffer filled for a native image of
// transfer syntax `ts` into host order in place and returns its samples.
// `pixelDataVr` is the VR of the file's Pixel Data element.
StoredSamples hostOrderSamples(std::span<char> gdcmBuffer, const gdcm::TransferSyntax& ts,
                               gdcm::VR pixelDataVr, const SampleLayout& layout);

}  // namespace ts::scans::detail
