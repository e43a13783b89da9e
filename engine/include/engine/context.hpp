#pragma once
// The Vulkan context: instance, debug messenger, physical device, device and
// one graphics queue. Validation (with synchronization validation) is enabled
// by ContextOptions::validation or TOOLSIGHT_VALIDATION=1; every message goes
// to the project's log and is counted, so tests can fail on any.
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>
#include <vulkan/vulkan_raii.hpp>

#include "core/result.hpp"

namespace ts::gfx {

struct ContextOptions {
  bool validation = false;      // also forced on by TOOLSIGHT_VALIDATION=1
  bool presentation = false;    // enable surface / swapchain extensions (needs GLFW initialised)
  std::string preferredDevice;  // substring of the device name; empty = discrete GPU, else lavapipe/CPU
  // Draw straight overlay strokes as wide lines where the device rasterises them as exact
  // rectangles (wideLines and strictLines); otherwise, or when false, as two triangles each.
  bool wideLines = true;
};

struct DeviceInfo {
  std::string name;
  std::string type;  // "discrete", "integrated", "virtual", "cpu", "other"
  std::string apiVersion;
  std::string driver;
  bool usable = false;  // Vulkan 1.3 with a graphics queue
  bool chosen = false;
};

class Context {
 public:
  static Result<std::unique_ptr<Context>> create(const ContextOptions& options);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  const vk::raii::Instance& instance() const { return instance_; }
  const vk::raii::PhysicalDevice& physicalDevice() const { return physical_; }
  const vk::raii::Device& device() const { return device_; }
  const vk::raii::Queue& queue() const { return queue_; }
  std::uint32_t queueFamily() const { return queueFamily_; }
  const DeviceInfo& deviceInfo() const { return info_; }
  const std::vector<DeviceInfo>& devices() const { return devices_; }
  bool validationEnabled() const { return validation_; }
  // Wide lines are enabled and rasterised as rectangles (see ContextOptions::wideLines).
  bool wideLines() const { return wideLines_; }

  // Number of validation warnings/errors reported since creation.
  std::uint32_t validationMessages() const { return validationMessages_.load(); }

  // Memory type index for the requirement bits and property flags (or an error).
  Result<std::uint32_t> memoryType(std::uint32_t typeBits, vk::MemoryPropertyFlags flags) const;

  // Records and submits a one-shot command buffer and waits for it (warm-up uploads only).
  Status submitAndWait(const std::function<void(const vk::raii::CommandBuffer&)>& record) const;

 private:
  Context() = default;
  static VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                  VkDebugUtilsMessageTypeFlagsEXT types,
                                                  const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                  void* self);

  vk::raii::Context loader_;
  vk::raii::Instance instance_{nullptr};
  vk::raii::DebugUtilsMessengerEXT messenger_{nullptr};
  vk::raii::PhysicalDevice physical_{nullptr};
  vk::raii::Device device_{nullptr};
  vk::raii::Queue queue_{nullptr};
  vk::raii::CommandPool uploadPool_{nullptr};
  std::uint32_t queueFamily_ = 0;
  DeviceInfo info_;
  std::vector<DeviceInfo> devices_;
  bool validation_ = false;
  bool wideLines_ = false;
  std::atomic<std::uint32_t> validationMessages_{0};
};

// True when TOOLSIGHT_VALIDATION=1 is set in the environment.
bool validationRequestedByEnvironment();

// Validation messages reported by every context of this process so far
// (the CLI turns a non-zero count into a failing exit status).
std::uint32_t totalValidationMessages();

}  // namespace ts::gfx
