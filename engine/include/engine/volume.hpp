#pragma once
// Volumes for ray marching: 16-bit voxels uploaded once as a 3D texture,
// plus a coarse min/max grid (one cell per kBlock³ voxels) for empty-space
// skipping. The engine knows nothing of DICOM: scans/ converts a series into
// VolumeData; the app maps it into the cube's box.
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

#include "core/result.hpp"
#include "engine/transfer_function.hpp"

namespace ts::gfx {

struct VolumeData {
  int nx = 0, ny = 0, nz = 0;         // voxels; x fastest, then y, then z
  std::vector<std::uint16_t> voxels;  // nx*ny*nz stored values
  float valueScale = 1.0f;            // value = stored * valueScale + valueOffset (the volume's units)
  float valueOffset = 0.0f;
};

// The coarse min/max grid of a volume: one cell per kBlockEdge³ voxels (the last ones partial),
// each the lowest and highest stored value over the cell plus a one-voxel apron, so trilinear
// samples near a cell's faces are covered. values: x fastest, then y, then z; min, max per cell.
struct VolumeBlocks {
  // Voxels per cell edge (the ray march's skipping step): 16 beat 8, 12 and 32 (bench_volume).
  static constexpr int kBlockEdge = 16;
  int nx = 0, ny = 0, nz = 0;         // cells
  std::vector<std::uint16_t> values;  // nx*ny*nz*2
};

// Checks a volume's size against its voxels and the 2 GiB limit.
Status checkVolume(const VolumeData& volume);
// The min/max grid of a checked volume.
VolumeBlocks volumeBlocks(const VolumeData& volume);

// A volume checked and summarised on the host, ready for its upload. Pure CPU, no Vulkan:
// made on any thread (a loader's worker), so the thread that renders only copies it up.
struct PreparedVolume {
  VolumeData data;
  VolumeBlocks blocks;
};
Result<PreparedVolume> prepareVolume(VolumeData volume);

// The streamed upload (Renderer::beginVolumeUpload): the voxels go up in slabs recorded into the
// frames' own command buffers, at most slabBytes a frame (whole slices, or rows of one slice when a
// slice is larger; at least one row). The frame's cost is mostly the GPU copy: on lavapipe (loaded
// 2-core machine) a frame streaming 512 KiB took 7 ms more than an empty one, 2 MiB 20 ms, 8 MiB
// 150 ms; 512 KiB takes a 256x256x96 volume up in 25 frames.
struct VolumeUploadParams {
  std::uint64_t slabBytes = std::uint64_t{512} << 10;
};

enum class VolumeMode : int { Mip = 0, Direct = 1, Iso = 2 };

using VolumeHandle = std::uint32_t;

struct VolumeDraw {
  VolumeHandle volume = 0;
  // Maps the unit box [-0.5, 0.5]³ (volume index space, x→i, y→j, z→k) to the camera frame (mm);
  // its columns carry the box's physical edge lengths.
  glm::mat4 boxToCamera{1.0f};
  VolumeMode mode = VolumeMode::Mip;
  // Volume values (the volume's units) mapped to [0, 1]. Mip: the grey of the largest value
  // along the ray, black at `low` (transparent), white at `high`. Direct: the span of the
  // transfer function's table. Iso: unused.
  ValueWindow window;
  // Direct: the transfer function (Renderer::addTransferFunction); the draw fails without one.
  std::optional<TransferHandle> transfer;
  float opacity = 1.0f;   // overall opacity multiplier, 0..1
  float isoValue = 0.5f;  // iso-surface threshold (volume units)
  int steps = 128;        // samples along the box diagonal
  // March at half resolution and upsample where the result is smooth, re-marching the
  // pixels at edges (the box's silhouette, organ and iso-surface edges) at full resolution.
  // Pays on smooth content (4x fewer rays at best); on noisy CT filling the view most
  // pixels re-march and it costs as much as one ray per pixel (docs/ARCHITECTURE.md).
  bool halfResolution = false;
  // Half resolution: a pixel takes the blend of its four half-resolution rays when they
  // differ by at most this much (premultiplied colour and opacity, 0..1); else it marches.
  float upsampleTolerance = 0.06f;
};

}  // namespace ts::gfx
