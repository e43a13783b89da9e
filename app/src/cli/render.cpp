// `toolsight render SCENE.json --out frame.png [--width W --height H]`
#include <iostream>

#include "app/cli.hpp"
#include "app/render/scene_render.hpp"
#include "app/scene/scene.hpp"
#include "engine/image_io.hpp"

namespace ts::cli {

void registerRender(CLI::App& app, Outcome& outcome) {
  struct Args {
    std::string scene, out;
    int width = 0, height = 0;
  };
  auto args = std::make_shared<Args>();
  auto* sub = app.add_subcommand("render", "Render a scene file off-screen to an image (see docs/SCENE.md)");
  sub->add_option("scene", args->scene, "Scene file (JSON)")->required();
  sub->add_option("--out,-o", args->out, "Output image (PNG)")->required();
  sub->add_option("--width", args->width, "Output width in px (default: the scene's)")->check(CLI::Range(1, 8192));
  sub->add_option("--height", args->height, "Output height in px (default: the scene's)")->check(CLI::Range(1, 8192));
  sub->callback([&outcome, args] {
    auto s = scene::loadScene(args->scene);
    if (!s) {
      outcome.status = fail(s.message());
      return;
    }
    int w = args->width, h = args->height;
    if ((w > 0) != (h > 0)) {  // one given: keep the scene's aspect ratio
      if (w > 0) h = std::max(1, static_cast<int>(std::lround(static_cast<double>(w) * s->height / s->width)));
      else w = std::max(1, static_cast<int>(std::lround(static_cast<double>(h) * s->width / s->height)));
    }
    gfx::ContextOptions opts;
    auto ctx = gfx::Context::create(opts);
    if (!ctx) {
      outcome.status = fail(ctx.message());
      return;
    }
    auto image = render::renderScene(**ctx, *s, w, h);
    if (!image) {
      outcome.status = fail(args->scene + ": " + image.message());
      return;
    }
    if (auto st = gfx::writeImage(args->out, *image); !st) {
      outcome.status = fail(st.message());
      return;
    }
    outcome.status = 0;
  });
}

}  // namespace ts::cli
