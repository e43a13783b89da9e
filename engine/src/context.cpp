#include "engine/context.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "core/log.hpp"

namespace ts::gfx {
namespace {
std::atomic<std::uint32_t> g_totalValidationMessages{0};

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

std::string typeName(vk::PhysicalDeviceType t) {
  switch (t) {
    case vk::PhysicalDeviceType::eDiscreteGpu:
      return "discrete";
    case vk::PhysicalDeviceType::eIntegratedGpu:
      return "integrated";
    case vk::PhysicalDeviceType::eVirtualGpu:
      return "virtual";
    case vk::PhysicalDeviceType::eCpu:
      return "cpu";
    default:
      return "other";
  }
}

int typeRank(vk::PhysicalDeviceType t) {
  switch (t) {
    case vk::PhysicalDeviceType::eDiscreteGpu:
      return 0;
    case vk::PhysicalDeviceType::eIntegratedGpu:
      return 1;
    case vk::PhysicalDeviceType::eVirtualGpu:
      return 2;
    case vk::PhysicalDeviceType::eCpu:
      return 3;
    default:
      return 4;
  }
}

std::string versionString(std::uint32_t v) {
  std::ostringstream s;
  s << VK_API_VERSION_MAJOR(v) << '.' << VK_API_VERSION_MINOR(v) << '.' << VK_API_VERSION_PATCH(v);
  return s.str();
}

}  // namespace

std::uint32_t totalValidationMessages() { return g_totalValidationMessages.load(); }

bool validationRequestedByEnvironment() {
  const char* v = std::getenv("TOOLSIGHT_VALIDATION");
  return v != nullptr && std::strcmp(v, "1") == 0;
}

VKAPI_ATTR VkBool32 VKAPI_CALL Context::onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                  VkDebugUtilsMessageTypeFlagsEXT /*types*/,
                                                  const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                  void* self) {
  auto* ctx = static_cast<Context*>(self);
  const bool isError = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) != 0;
  ctx->validationMessages_.fetch_add(1);
  g_totalValidationMessages.fetch_add(1);
  std::string text = std::string("vulkan: ") + (data->pMessageIdName ? data->pMessageIdName : "") + ": " +
                     (data->pMessage ? data->pMessage : "");
  if (isError) {
    log::error(text);
  } else {
    log::warn(text);
  }
  return VK_FALSE;
}

Result<std::unique_ptr<Context>> Context::create(const ContextOptions& options) {
  std::unique_ptr<Context> ctx(new Context());
  try {
    ctx->validation_ = options.validation || validationRequestedByEnvironment();
    std::vector<const char*> layers;
    std::vector<const char*> extensions;
    if (ctx->validation_) {
      const auto available = ctx->loader_.enumerateInstanceLayerProperties();
      const bool found = std::any_of(available.begin(), available.end(), [](const vk::LayerProperties& p) {
        return std::strcmp(p.layerName, kValidationLayer) == 0;
      });
      if (!found) {
        return makeError(
            "validation requested but VK_LAYER_KHRONOS_validation is not installed "
            "(Debian package vulkan-validationlayers)");
      }
      layers.push_back(kValidationLayer);
    }
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (options.presentation) {
      std::uint32_t count = 0;
      const char** glfwExt = glfwGetRequiredInstanceExtensions(&count);
      if (glfwExt == nullptr) return makeError("GLFW: no Vulkan surface extensions (no display?)");
      for (std::uint32_t i = 0; i < count; ++i) extensions.push_back(glfwExt[i]);
    }

    vk::ApplicationInfo app{.pApplicationName = "ToolSight",
                            .applicationVersion = 1,
                            .pEngineName = "ToolSight engine",
                            .engineVersion = 1,
                            .apiVersion = VK_API_VERSION_1_3};
    const std::array enables{vk::ValidationFeatureEnableEXT::eSynchronizationValidation};
    vk::ValidationFeaturesEXT features{
        .enabledValidationFeatureCount = static_cast<std::uint32_t>(enables.size()),
        .pEnabledValidationFeatures = enables.data()};
    using Sev = vk::DebugUtilsMessageSeverityFlagBitsEXT;
    using Typ = vk::DebugUtilsMessageTypeFlagBitsEXT;
    vk::DebugUtilsMessengerCreateInfoEXT messengerInfo{
        .messageSeverity = Sev::eWarning | Sev::eError,
        .messageType = Typ::eGeneral | Typ::eValidation | Typ::ePerformance,
        .pfnUserCallback = &Context::onMessage,
        .pUserData = ctx.get()};
    if (ctx->validation_) features.pNext = &messengerInfo;
    vk::InstanceCreateInfo ici{.pNext = ctx->validation_ ? &features : nullptr,
                               .pApplicationInfo = &app,
                               .enabledLayerCount = static_cast<std::uint32_t>(layers.size()),
                               .ppEnabledLayerNames = layers.data(),
                               .enabledExtensionCount = static_cast<std::uint32_t>(extensions.size()),
                               .ppEnabledExtensionNames = extensions.data()};
    ctx->instance_ = vk::raii::Instance(ctx->loader_, ici);
    if (ctx->validation_) ctx->messenger_ = vk::raii::DebugUtilsMessengerEXT(ctx->instance_, messengerInfo);

    // Choose: preferred name, else the best-ranked usable device (discrete > integrated > ... > cpu).
    vk::raii::PhysicalDevices physicals(ctx->instance_);
    int best = -1;
    int bestRank = 1 << 30;
    for (std::size_t i = 0; i < physicals.size(); ++i) {
      const auto props = physicals[i].getProperties();
      DeviceInfo di;
      di.name = props.deviceName.data();
      di.type = typeName(props.deviceType);
      di.apiVersion = versionString(props.apiVersion);
      di.driver = versionString(props.driverVersion);
      bool graphics = false;
      for (const auto& q : physicals[i].getQueueFamilyProperties()) {
        graphics = graphics || static_cast<bool>(q.queueFlags & vk::QueueFlagBits::eGraphics);
      }
      di.usable = graphics && props.apiVersion >= VK_API_VERSION_1_3;
      int rank = typeRank(props.deviceType);
      if (!options.preferredDevice.empty() && di.name.find(options.preferredDevice) != std::string::npos)
        rank = -1;
      if (di.usable && rank < bestRank) {
        bestRank = rank;
        best = static_cast<int>(i);
      }
      ctx->devices_.push_back(di);
    }
    if (best < 0)
      return makeError(
          "no usable Vulkan 1.3 device with a graphics queue (is mesa-vulkan-drivers installed?)");
    ctx->devices_[static_cast<std::size_t>(best)].chosen = true;
    ctx->info_ = ctx->devices_[static_cast<std::size_t>(best)];
    ctx->physical_ = std::move(physicals[static_cast<std::size_t>(best)]);

    const auto families = ctx->physical_.getQueueFamilyProperties();
    for (std::uint32_t i = 0; i < families.size(); ++i) {
      if (families[i].queueFlags & vk::QueueFlagBits::eGraphics) {
        ctx->queueFamily_ = i;
        break;
      }
    }
    const float priority = 1.0f;
    vk::DeviceQueueCreateInfo qci{
        .queueFamilyIndex = ctx->queueFamily_, .queueCount = 1, .pQueuePriorities = &priority};
    std::vector<const char*> deviceExt;
    if (options.presentation) deviceExt.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    vk::PhysicalDeviceVulkan13Features f13{.synchronization2 = VK_TRUE, .dynamicRendering = VK_TRUE};
    vk::PhysicalDeviceFeatures2 f2{.pNext = &f13};
    // Rectangles of any width up to the range's end: lavapipe's lines are one primitive each.
    ctx->wideLines_ = options.wideLines && ctx->physical_.getFeatures().wideLines &&
                      ctx->physical_.getProperties().limits.strictLines;
    f2.features.wideLines = ctx->wideLines_ ? VK_TRUE : VK_FALSE;
    vk::DeviceCreateInfo dci{.pNext = &f2,
                             .queueCreateInfoCount = 1,
                             .pQueueCreateInfos = &qci,
                             .enabledExtensionCount = static_cast<std::uint32_t>(deviceExt.size()),
                             .ppEnabledExtensionNames = deviceExt.data()};
    ctx->device_ = vk::raii::Device(ctx->physical_, dci);
    ctx->queue_ = vk::raii::Queue(ctx->device_, ctx->queueFamily_, 0);
    ctx->uploadPool_ = vk::raii::CommandPool(
        ctx->device_, vk::CommandPoolCreateInfo{.flags = vk::CommandPoolCreateFlagBits::eTransient,
                                                .queueFamilyIndex = ctx->queueFamily_});
    log::info("vulkan device: " + ctx->info_.name);
  } catch (const vk::SystemError& e) {
    return makeError(std::string("Vulkan initialisation failed: ") + e.what());
  }
  return ctx;
}

Context::~Context() {
  if (*device_) device_.waitIdle();
}

Result<std::uint32_t> Context::memoryType(std::uint32_t typeBits, vk::MemoryPropertyFlags flags) const {
  const auto props = physical_.getMemoryProperties();
  for (std::uint32_t i = 0; i < props.memoryTypeCount; ++i) {
    if ((typeBits & (1u << i)) && (props.memoryTypes[i].propertyFlags & flags) == flags) return i;
  }
  return makeError("no Vulkan memory type with the requested properties");
}

Status Context::submitAndWait(const std::function<void(const vk::raii::CommandBuffer&)>& record) const {
  try {
    vk::raii::CommandBuffers cbs(
        device_,
        vk::CommandBufferAllocateInfo{
            .commandPool = *uploadPool_, .level = vk::CommandBufferLevel::ePrimary, .commandBufferCount = 1});
    auto& cb = cbs[0];
    cb.begin(vk::CommandBufferBeginInfo{.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
    record(cb);
    cb.end();
    vk::raii::Fence fence(device_, vk::FenceCreateInfo{});
    vk::CommandBuffer raw = *cb;
    queue_.submit(vk::SubmitInfo{.commandBufferCount = 1, .pCommandBuffers = &raw}, *fence);
    const auto r = device_.waitForFences(*fence, VK_TRUE, UINT64_MAX);
    if (r != vk::Result::eSuccess)
      return makeError("upload: waiting for the fence failed: " + vk::to_string(r));
  } catch (const vk::SystemError& e) {
    return makeError(std::string("upload failed: ") + e.what());
  }
  return {};
}

}  // namespace ts::gfx
