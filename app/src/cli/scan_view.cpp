// `toolsight scan view PATH [--series N] [--slice N] [--window C,W] [--out view.png] [--frames N]
// [--size WxH]`:
// the scan view (thesis §4.1–4.3) in its own window, on the second monitor when
// there is one, or rendered once off-screen with --out. Keys: Right/Down/Page
// Down/Space next, Left/Up/Page Up previous, +/- window wider/narrower,
// ]/[ level up/down, R the file's window, Esc/Q close.
#include "app/scanview/scan_view.hpp"

#include <GLFW/glfw3.h>

#include <deque>
#include <iostream>
#include <optional>
#include <sstream>

#include "app/cli.hpp"
#include "app/cli_flags.hpp"
#include "core/output_guard.hpp"
#include "engine/image_io.hpp"
#include "engine/offscreen_target.hpp"
#include "engine/window_target.hpp"
#include "scans/catalogue.hpp"
#include "scans/display.hpp"

namespace ts::cli {
namespace {

std::optional<scanview::ScanCommand> commandForKey(int key) {
  using C = scanview::ScanCommand;
  switch (key) {
    case GLFW_KEY_RIGHT:
    case GLFW_KEY_DOWN:
    case GLFW_KEY_PAGE_DOWN:
    case GLFW_KEY_SPACE:
      return C::Next;
    case GLFW_KEY_LEFT:
    case GLFW_KEY_UP:
    case GLFW_KEY_PAGE_UP:
      return C::Previous;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD:
      return C::WiderWindow;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT:
      return C::NarrowerWindow;
    case GLFW_KEY_RIGHT_BRACKET:
      return C::LevelUp;
    case GLFW_KEY_LEFT_BRACKET:
      return C::LevelDown;
    case GLFW_KEY_R:
      return C::ResetWindow;
    default:
      return std::nullopt;
  }
}

struct KeyQueue {
  std::deque<int> keys;
  bool close = false;
};

void onKey(GLFWwindow* window, int key, int /*scancode*/, int action, int /*mods*/) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  auto* q = static_cast<KeyQueue*>(glfwGetWindowUserPointer(window));
  if (q == nullptr) return;
  if (key == GLFW_KEY_ESCAPE || key == GLFW_KEY_Q)
    q->close = true;
  else
    q->keys.push_back(key);
}

Result<std::pair<int, int>> parseSize(const std::string& text) {
  int w = 0, h = 0;
  char x = 0;
  std::istringstream in(text);
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || !in.eof() || w < 64 || h < 64 || w > 8192 || h > 8192)
    return makeError("--size " + text + ": expected WxH, each 64-8192 (e.g. 1024x768)");
  return std::pair{w, h};
}

// What the view shows first; unset: the middle slice / the first image and the file's window.
struct FirstView {
  std::optional<std::size_t> slice;
  std::string windowText;
};

int runView(const std::string& path, int seriesIndex, const std::string& out, int frames,
            const std::string& sizeText, const FirstView& first) {
  auto size = parseSize(sizeText);
  if (!size) return fail(size.message());
  std::optional<scans::Window> firstWindow;
  if (!first.windowText.empty()) {
    auto w = scans::parseWindow(first.windowText);
    if (!w) return fail("--window: " + w.message());
    firstWindow = *w;
  }
  if (auto st = refuseOutputThatIsInput(out, {{"PATH", path, true}}); !st) return fail(st.message());
  auto cat = scans::scanFolder(path);
  if (!cat) return fail(cat.message());
  const auto all = cat->allSeries();
  if (all.empty()) {
    if (!cat->errors.empty())
      return fail(cat->errors.front().file.string() + ": " + cat->errors.front().reason);
    return fail(path + ": no DICOM images found");
  }
  if (seriesIndex < 0 || static_cast<std::size_t>(seriesIndex) >= all.size())
    return fail(path + ": --series " + std::to_string(seriesIndex) + " out of range (the folder holds " +
                std::to_string(all.size()) + " series)");
  scanview::ScanView view;
  if (auto st = view.open(*all[static_cast<std::size_t>(seriesIndex)]); !st) return fail(st.message());
  if (first.slice)
    if (auto st = view.show(*first.slice); !st) return fail(path + ": " + st.message());
  if (firstWindow) view.setWindow(*firstWindow);
  const auto [width, height] = *size;

  gfx::ContextOptions opts;
  if (out.empty()) {
    if (auto st = gfx::initWindowing(); !st) return fail(st.message());
    opts.presentation = true;
  }
  auto ctx = gfx::Context::create(opts);
  if (!ctx) return fail(ctx.message());
  gfx::Intrinsics k;
  k.width = width;
  k.height = height;
  cv::Mat canvas;
  gfx::FrameContent frame;
  if (!out.empty()) {
    auto target = gfx::OffscreenTarget::create(
        **ctx, {static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height)});
    if (!target) return fail(target.message());
    auto renderer = gfx::Renderer::create(**ctx, **target, k);
    if (!renderer) return fail(renderer.message());
    view.compose(width, height, canvas, frame);
    auto img = (*renderer)->renderAndRead(frame);
    if (!img) return fail(img.message());
    if (auto st = gfx::writeImage(out, *img); !st) return fail(st.message());
    return 0;
  }
  auto window = gfx::WindowTarget::create(**ctx, width, height, "ToolSight scan view");
  if (!window) return fail(window.message());
  // Thesis §4: the scans open on the second monitor (the surgeon's view keeps the first).
  if (!(*window)->moveToMonitor(1)) std::cerr << "scan view: one monitor only, the view opens on it\n";
  KeyQueue keys;
  glfwSetWindowUserPointer((*window)->window(), &keys);
  glfwSetKeyCallback((*window)->window(), onKey);
  auto renderer = gfx::Renderer::create(**ctx, **window, k);
  if (!renderer) return fail(renderer.message());
  for (int n = 0; frames <= 0 || n < frames; ++n) {
    glfwPollEvents();
    if (keys.close || (*window)->shouldClose()) break;
    while (!keys.keys.empty()) {
      if (auto c = commandForKey(keys.keys.front())) view.apply(*c);
      keys.keys.pop_front();
    }
    const vk::Extent2D ext = (*window)->extent();
    k.width = static_cast<int>(ext.width);
    k.height = static_cast<int>(ext.height);
    (*renderer)->setCamera(k);
    view.compose(k.width, k.height, canvas, frame);
    if (auto st = (*renderer)->render(frame); !st) return fail(st.message());
    if (frames <= 0) glfwWaitEventsTimeout(0.05);  // interactive: redraw on input, not in a busy loop
  }
  (*renderer)->waitIdle();
  glfwSetWindowUserPointer((*window)->window(), nullptr);
  return 0;
}

}  // namespace

void registerScanView(CLI::App* scan, Outcome& outcome) {
  struct Args {
    std::string path, out, size = "1024x768", window;
    int series = 0, frames = 0, slice = 0;
  };
  auto args = std::make_shared<Args>();
  auto* v =
      scan->add_subcommand("view", "Show a series in the scan view window (the second monitor when present)");
  v->add_option("PATH", args->path, "File, folder or DICOMDIR")->required();
  v->add_option("--series", args->series, "Which series of the catalogue: [N] in scan info (0 = newest)")
      ->check(wholeNumber(0, 1000000))
      ->capture_default_str();
  v->add_option(
      "--out", args->out,
      "Render the view once off-screen to this PNG instead of opening a window (default: the window)");
  v->add_option("--frames", args->frames, "Close the window after N frames (0: when the user closes it)")
      ->check(wholeNumber(0, 1000000000))
      ->capture_default_str();
  v->add_option("--size", args->size, "Window or image size WxH (default 1024x768)");
  v->add_option("--slice", args->slice,
                "Slice (in position order) or image to show first, 0-based (default: the middle slice, "
                "the first image)")
      ->check(wholeNumber(0, 1000000));
  v->add_option("--window", args->window, "CENTRE,WIDTH in modality units (default: from the file)");
  v->footer("Example: toolsight scan view patient/ --series 0 --slice 40 --out view.png");
  v->callback([&outcome, args, v] {
    FirstView first;
    if (v->count("--slice") > 0) first.slice = static_cast<std::size_t>(args->slice);
    first.windowText = args->window;
    outcome.status = runView(args->path, args->series, args->out, args->frames, args->size, first);
  });
}

}  // namespace ts::cli
