// `toolsight render SCENE.json --out frame.png [--width W --height H]`
#include <iostream>
#include <variant>
#include <vector>

#include "app/cli.hpp"
#include "app/cli_flags.hpp"
#include "app/render/scene_render.hpp"
#include "app/scene/scene.hpp"
#include "core/output_guard.hpp"
#include "engine/image_io.hpp"

namespace ts::cli {

namespace {

// What rendering the scene reads: the file, its background image and the series folders of its volumes.
std::vector<NamedInput> sceneInputs(const std::string& file, const scene::Scene& s) {
  std::vector<NamedInput> inputs{{"the scene", file}};
  if (s.background.image) inputs.push_back({"the scene's background image", *s.background.image});
  for (const scene::Layer& layer : s.layers)
    if (const auto* v = std::get_if<scene::VolumeLayer>(&layer); v && v->source.rfind("phantom:", 0) != 0)
      inputs.push_back({"the scene's volume series", v->source, true});
  return inputs;
}

}  // namespace

void registerRender(CLI::App& app, Outcome& outcome) {
  struct Args {
    std::string scene, out;
    int width = 0, height = 0;
  };
  auto args = std::make_shared<Args>();
  auto* sub = app.add_subcommand("render", "Render a scene file off-screen to an image (see docs/SCENE.md)");
  sub->add_option("SCENE", args->scene, "Scene file (JSON, docs/SCENE.md)")->required();
  sub->add_option("--out,-o", args->out, "Output image (PNG)")->required();
  sub->add_option("--width", args->width, "Output width in px (default: the scene's)")
      ->check(wholeNumber(1, 8192));
  sub->add_option("--height", args->height, "Output height in px (default: the scene's)")
      ->check(wholeNumber(1, 8192));
  sub->footer("Example: toolsight render examples/scene.json --out scene.png");
  sub->callback([&outcome, args] {
    auto s = scene::loadScene(args->scene);
    if (!s) {
      outcome.status = fail(s.message());
      return;
    }
    if (auto st = refuseOutputThatIsInput(args->out, sceneInputs(args->scene, *s)); !st) {
      outcome.status = fail(st.message());
      return;
    }
    int w = args->width, h = args->height;
    if ((w > 0) != (h > 0)) {  // one given: keep the scene's aspect ratio
      if (w > 0)
        h = std::max(1, static_cast<int>(std::lround(static_cast<double>(w) * s->height / s->width)));
      else
        w = std::max(1, static_cast<int>(std::lround(static_cast<double>(h) * s->width / s->height)));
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
