// `toolsight demo [--out out/demo.png]`: renders the embedded demo off-screen.
#include <filesystem>
#include <iostream>

#include "app/cli.hpp"
#include "app/cli_flags.hpp"
#include "app/render/demo_scene.hpp"
#include "engine/context.hpp"
#include "engine/image_io.hpp"

namespace ts::cli {

void registerDemo(CLI::App& app, Outcome& outcome) {
  struct Args {
    std::string out = "out/demo.png";
    int width = 640, height = 480;
  };
  auto args = std::make_shared<Args>();
  auto* sub = app.add_subcommand("demo", "Render the embedded demo scene off-screen (no input files needed)");
  sub->add_option("--out,-o", args->out, "Output image")->capture_default_str();
  sub->add_option("--width", args->width, "Width in px")->check(wholeNumber(16, 8192))->capture_default_str();
  sub->add_option("--height", args->height, "Height in px")
      ->check(wholeNumber(16, 8192))
      ->capture_default_str();
  sub->footer("Example: toolsight demo --out demo.png");
  sub->callback([&outcome, args] {
    auto ctx = gfx::Context::create({});
    if (!ctx) {
      outcome.status = fail(ctx.message());
      return;
    }
    auto img = render::renderDemo(**ctx, args->width, args->height);
    if (!img) {
      outcome.status = fail("demo: " + img.message());
      return;
    }
    const std::filesystem::path out(args->out);
    std::error_code ec;
    if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path(), ec);
    if (auto st = gfx::writeImage(out, *img); !st) {
      outcome.status = fail(st.message());
      return;
    }
    std::cout << "wrote " << out.string() << '\n';
    outcome.status = 0;
  });
}

}  // namespace ts::cli
