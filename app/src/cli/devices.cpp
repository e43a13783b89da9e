// `toolsight devices`: the Vulkan devices and which one ToolSight uses.
#include <iostream>

#include "app/cli.hpp"
#include "engine/context.hpp"

namespace ts::cli {

void registerDevices(CLI::App& app, Outcome& outcome) {
  auto* sub = app.add_subcommand("devices", "List the Vulkan devices and say which one is used");
  sub->footer("Example: toolsight devices");
  sub->callback([&outcome] {
    gfx::ContextOptions opts;
    auto ctx = gfx::Context::create(opts);
    if (!ctx) {
      outcome.status = fail(ctx.message());
      return;
    }
    for (const auto& d : (*ctx)->devices()) {
      std::cout << (d.chosen ? "* " : "  ") << d.name << "  [" << d.type << ", Vulkan " << d.apiVersion << "]"
                << (d.usable ? "" : "  (unusable: needs Vulkan 1.3 with graphics)")
                << (d.chosen ? "  <- used" : "") << '\n';
    }
    outcome.status = 0;
  });
}

}  // namespace ts::cli
