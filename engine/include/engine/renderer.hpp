#pragma once
// The renderer: composites, in this order, (1) the video frame, (2) lit
// meshes with depth (opaque, then translucent triangles sorted back to
// front), (3) the vector overlay, (4) text — into an off-screen or a window
// target. Frames in flight each own their command buffer, fence, staging
// memory and vertex buffers; nothing is created per frame after warm-up,
// and anything replaced is retired until its slot's fence has signalled.
#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <memory>
#include <opencv2/core.hpp>
#include <span>
#include <vector>
#include <vulkan/vulkan_raii.hpp>

#include "core/result.hpp"
#include "engine/camera.hpp"
#include "engine/context.hpp"
#include "engine/mesh.hpp"
#include "engine/overlay.hpp"
#include "engine/target.hpp"
#include "engine/volume.hpp"

namespace ts::gfx {

using MeshHandle = std::uint32_t;

struct MeshDraw {
  MeshHandle mesh = 0;
  glm::mat4 model{1.0f};  // object -> camera frame (mm), rigid
  glm::vec4 tint{1.0f};   // multiplies the vertex colours (alpha too)
};

struct Lighting {
  float referenceMm = 80.0f;  // distance at which the light at the lens has unit intensity (inverse square)
  float ambient = 0.18f;
  float specular = 0.35f;
  float shininess = 40.0f;
};

struct FrameContent {
  const cv::Mat* video = nullptr;  // BGR8 (CV_8UC3), any size; nullptr: clearColor
  glm::vec4 clearColor{0, 0, 0, 1};
  bool undistortVideo = false;  // through the table set by Renderer::setUndistortion
  std::vector<MeshDraw> meshes;
  std::vector<VolumeDraw> volumes;  // ray-marched after the meshes, under the overlay
  Lighting lighting;
  Overlay overlay;  // vector overlay + text items; camera set by the renderer
  void clear() {
    video = nullptr;
    meshes.clear();
    volumes.clear();
    overlay.clear();
  }
};

class FontAtlas;
struct FrameSlot;
struct Pipelines;

class Renderer {
 public:
  static constexpr std::uint32_t kFramesInFlight = 2;

  static Result<std::unique_ptr<Renderer>> create(const Context& ctx, RenderTarget& target,
                                                  const Intrinsics& camera);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  void setCamera(const Intrinsics& camera) { camera_ = camera; }
  const Intrinsics& camera() const { return camera_; }

  // Uploads a mesh once (warm-up); returns its handle.
  Result<MeshHandle> addMesh(const MeshData& mesh);
  // Uploads a volume once (3D texture + min/max block grid) and waits for the copy: drawable at once.
  // Refuses > 2 GiB or beyond the device's 3D limit.
  Result<VolumeHandle> addVolume(const VolumeData& volume);
  Result<VolumeHandle> addVolume(const PreparedVolume& volume);
  // Starts a streamed upload: creates the images now (an asked upload), then each frame rendered
  // copies at most params.slabBytes of the volume, recorded into that frame's own command buffer
  // ahead of its passes (no wait, no other submission). A VolumeDraw of it is skipped until
  // volumeReady(handle), which turns true with the frame that records the last slab (and draws it).
  Result<VolumeHandle> beginVolumeUpload(PreparedVolume volume, const VolumeUploadParams& params = {});
  bool volumeReady(VolumeHandle volume) const;
  // Builds the pipelines a VolumeDraw of this mode needs (else built on its first draw): a viewer
  // that will draw a volume calls it at set-up, so the frame that first draws it compiles nothing.
  Status prepareVolumePipelines(VolumeMode mode, bool halfResolution);
  // Uploads a transfer function once (a small 1D texture) for VolumeDraw::transfer; refuses
  // fewer than kMinEntries or more than kMaxEntries entries, or a channel outside [0, 1].
  Result<TransferHandle> addTransferFunction(const TransferFunction& transfer);
  // Builds the undistortion table for video of the camera's size (computed once).
  Status setUndistortion(const Intrinsics& cameraWithDistortion);

  // Records and submits one frame; returns once submitted (and presented).
  // `rendered` (optional) tells whether a frame was drawn (a minimised window draws none).
  Status render(FrameContent& frame, bool* rendered = nullptr);
  // Renders and reads the result back as a BGR8 image (off-screen or a presentable
  // swapchain image with TRANSFER_SRC), waiting for the GPU.
  Result<cv::Mat> renderAndRead(FrameContent& frame);
  // The same into `bgr`, whose buffer is reused when it has the frame's size and type (a
  // renderer read every frame allocates nothing after the first).
  Status renderAndRead(FrameContent& frame, cv::Mat& bgr);
  // Waits until every submitted frame is done.
  void waitIdle();
  // Waits until the last frame submitted by render() is done (its fence signalled): the viewer's
  // "composite done" stamp. Nothing submitted yet: returns at once.
  Status waitLastFrame();
  // Renders and waits for an invisible frame in each frame slot (black video of the target's size,
  // every overlay pipeline drawn with zero alpha, text at each of the sizes given): lavapipe compiles a
  // pipeline's code on its first draw and a text size's first use re-uploads the glyph atlas, so
  // a live viewer calls this before its stream starts (engine/src/renderer_warm_up.cpp).
  Status warmUp(std::span<const float> textSizesPx = {});

  std::uint64_t framesRendered() const { return frameNumber_; }
  // Resources created while rendering after warm-up (growth of buffers, resized images): 0 in steady state.
  std::uint64_t lateAllocations() const { return lateAllocations_; }
  // Resources the caller asked for after warm-up (addMesh, addVolume, addTransferFunction,
  // setUndistortion: a scan opened, a volume loaded): declared uploads, not late allocations.
  std::uint64_t uploadsAfterWarmUp() const { return uploadsAfterWarmUp_; }
  void markWarm() { warm_ = true; }

 private:
  Renderer(const Context& ctx, RenderTarget& target);
  Status prepareSlot(FrameSlot& slot, const FrameContent& frame);
  Status uploadVideo(FrameSlot& slot, const cv::Mat& bgr, bool direct);
  Status uploadOverlay(FrameSlot& slot, const Overlay& overlay);
  void recordOverlay(const FrameSlot& slot, const Overlay& overlay);
  bool drawnAsLines(const OverlayBatch& batch) const;  // else as two triangles per stroke
  Status ensureAtlas();
  Status ensureVolumeResources(FrameSlot& slot, const FrameContent& frame);
  Result<VolumeHandle> addVolume(const VolumeData& volume, const VolumeBlocks& blocks);
  bool drawable(const VolumeDraw& draw) const;
  void stageVolumeSlabs(FrameSlot& slot);
  void recordVolumeSlabs(const FrameSlot& slot);
  void recordVolumeHalf(FrameSlot& slot, const FrameContent& frame);
  void recordVolumes(const FrameSlot& slot, const FrameContent& frame);
  void record(FrameSlot& slot, const TargetImage& image, FrameContent& frame, bool readback);
  Status submitFrame(FrameContent& frame, bool readback, bool* rendered, FrameSlot** used);
  void countAllocation() {  // while rendering a frame
    if (warm_) ++lateAllocations_;
  }
  void countUpload() {  // inside an upload the caller asked for
    if (warm_) ++uploadsAfterWarmUp_;
  }

  const Context& ctx_;
  RenderTarget& target_;
  Intrinsics camera_;
  std::unique_ptr<Pipelines> pipelines_;
  vk::raii::DescriptorPool descriptorPool_{nullptr};  // before every set allocated from it
  std::vector<std::unique_ptr<FrameSlot>> slots_;
  struct MeshGpu;
  std::vector<std::unique_ptr<MeshGpu>> meshes_;
  struct VolumeGpu;
  std::vector<std::unique_ptr<VolumeGpu>> volumes_;
  Result<std::unique_ptr<VolumeGpu>> createVolume(const VolumeData& volume, const VolumeBlocks& blocks);
  struct VolumeStream;
  std::vector<VolumeStream> streams_;  // in the order asked: the first one streams first
  struct TransferGpu;
  Result<std::unique_ptr<TransferGpu>> uploadTransfer(const TransferFunction& transfer);
  std::vector<std::unique_ptr<TransferGpu>> transfers_;
  std::unique_ptr<TransferGpu> noTransfer_;  // fully transparent: bound where a draw has none
  const TransferGpu& transferOf(const VolumeDraw& draw) const;
  std::unique_ptr<FontAtlas> font_;
  struct SharedImages;
  std::unique_ptr<SharedImages> shared_;
  vk::raii::DescriptorSet atlasSet_{nullptr};
  std::uint64_t frameNumber_ = 0;
  std::uint64_t lateAllocations_ = 0;
  std::uint64_t uploadsAfterWarmUp_ = 0;
  bool warm_ = false;
  float maxLineWidth_ = 0.0f;  // the device's widest line (px)
  // Scratch reused every frame (no per-frame allocation once grown).
  struct Scratch;
  std::unique_ptr<Scratch> scratch_;
};

}  // namespace ts::gfx
