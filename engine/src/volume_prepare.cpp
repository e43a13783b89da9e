// The host side of a volume's upload: its checks and its min/max block grid.
// No Vulkan here: a loader's worker thread prepares the volume.
#include <algorithm>
#include <string>

#include "engine/volume.hpp"

namespace ts::gfx {

Status checkVolume(const VolumeData& v) {
  if (v.nx <= 0 || v.ny <= 0 || v.nz <= 0) return makeError("volume: dimensions must be positive");
  const std::uint64_t count =
      static_cast<std::uint64_t>(v.nx) * static_cast<std::uint64_t>(v.ny) * static_cast<std::uint64_t>(v.nz);
  if (count * 2 > (std::uint64_t{2} << 30)) return makeError("volume: larger than 2 GiB");
  if (v.voxels.size() != count) {
    return makeError("volume: " + std::to_string(v.voxels.size()) + " voxels given, " + std::to_string(v.nx) +
                     "x" + std::to_string(v.ny) + "x" + std::to_string(v.nz) + " needs " +
                     std::to_string(count));
  }
  return {};
}

VolumeBlocks volumeBlocks(const VolumeData& v) {
  constexpr int kBlock = VolumeBlocks::kBlockEdge;
  VolumeBlocks b;
  b.nx = (v.nx + kBlock - 1) / kBlock;
  b.ny = (v.ny + kBlock - 1) / kBlock;
  b.nz = (v.nz + kBlock - 1) / kBlock;
  b.values.resize(static_cast<std::size_t>(b.nx) * b.ny * b.nz * 2);
  for (int k = 0; k < b.nz; ++k)
    for (int j = 0; j < b.ny; ++j)
      for (int i = 0; i < b.nx; ++i) {
        std::uint16_t lo = 65535, hi = 0;
        for (int z = std::max(0, k * kBlock - 1); z < std::min(v.nz, (k + 1) * kBlock + 1); ++z)
          for (int y = std::max(0, j * kBlock - 1); y < std::min(v.ny, (j + 1) * kBlock + 1); ++y) {
            const std::uint16_t* row = v.voxels.data() + (static_cast<std::size_t>(z) * v.ny + y) * v.nx;
            for (int x = std::max(0, i * kBlock - 1); x < std::min(v.nx, (i + 1) * kBlock + 1); ++x) {
              lo = std::min(lo, row[x]);
              hi = std::max(hi, row[x]);
            }
          }
        const std::size_t at = ((static_cast<std::size_t>(k) * b.ny + j) * b.nx + i) * 2;
        b.values[at] = lo;
        b.values[at + 1] = hi;
      }
  return b;
}

Result<PreparedVolume> prepareVolume(VolumeData volume) {
  if (auto st = checkVolume(volume); !st) return st.error();
  PreparedVolume p;
  p.blocks = volumeBlocks(volume);
  p.data = std::move(volume);
  return p;
}

}  // namespace ts::gfx
