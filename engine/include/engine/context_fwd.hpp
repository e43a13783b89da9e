#pragma once
// gfx::Context declared, not defined, for headers that only pass a context by
// reference: its definition includes <vulkan/vulkan_raii.hpp>, the costliest
// header of the build (about 5 s of CPU per source that parses it). Sources
// that call the context include engine/context.hpp.
namespace ts::gfx {
class Context;
}  // namespace ts::gfx
