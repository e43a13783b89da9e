#include "stored_samples.hpp"

#include <algorithm>
#include <bit>

namespace ts::scans::detail {

static_assert(std::endian::native == std::endian::little, "the sample decoder assumes a little-endian host");

void reorderWideBigEndianSamples(std::span<char> bytes, unsigned vrUnitBytes, unsigned sampleBytes) {
  if (vrUnitBytes == 0 || sampleBytes <= vrUnitBytes || sampleBytes % vrUnitBytes != 0) return;
  for (std::size_t s = 0; s + sampleBytes <= bytes.size(); s += sampleBytes) {
    char* sample = bytes.data() + s;
    // Reversing the whole sample, then each unit back, reverses the order of the units.
    std::reverse(sample, sample + sampleBytes);
    for (unsigned u = 0; u < sampleBytes; u += vrUnitBytes)
      std::reverse(sample + u, sample + u + vrUnitBytes);
  }
}

unsigned vrUnitBytes(gdcm::VR vr) {
  if (vr == gdcm::VR::OW) return 2;
  if (vr == gdcm::VR::OL || vr == gdcm::VR::OF) return 4;
  if (vr == gdcm::VR::OD || vr == gdcm::VR::OV) return 8;
  return 1;
}

StoredSamples::StoredSamples(const char* hostOrder, const SampleLayout& layout)
    : bytes_(hostOrder),
      bitsAllocated_(layout.bitsAllocated),
      bitsStored_(layout.bitsStored),
      shift_(layout.highBit + 1u - layout.bitsStored),
      isSigned_(layout.isSigned),
      mask_(layout.bitsStored >= 32 ? 0xFFFFFFFFu : ((1u << layout.bitsStored) - 1u)) {}

StoredSamples hostOrderSamples(std::span<char> gdcmBuffer, const gdcm::TransferSyntax& ts,
                               gdcm::VR pixelDataVr, const SampleLayout& layout) {
  if (ts == gdcm::TransferSyntax::ExplicitVRBigEndian && layout.bitsAllocated >= 8)
    reorderWideBigEndianSamples(gdcmBuffer, vrUnitBytes(pixelDataVr), layout.bitsAllocated / 8);
  return StoredSamples(gdcmBuffer.data(), layout);
}

}  // namespace ts::scans::detail
