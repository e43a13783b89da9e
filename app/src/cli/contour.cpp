// toolsight contour --seeds seeds.csv --size WxH [--image frame.png --refine snake]
//                   [--polygon] [--truth mask.png] [--mask-out mask.png] [--json]
#include <iostream>
#include <string_view>

#include "app/cli.hpp"
#include "app/interaction/contour_job.hpp"
#include "core/atomic_file.hpp"
#include "core/output_guard.hpp"

namespace ts::cli {

namespace {

struct ContourArgs {
  std::string seeds, size, image, refine, truth, maskOut;
  bool polygon = false, json = false;
};

// --mask-out: a PNG, never one of the inputs.
Status checkMaskOut(const ContourArgs& a) {
  if (a.maskOut.empty()) return {};
  if (auto st = refuseOutputThatIsInput(a.maskOut,
                                        {{"--seeds", a.seeds}, {"--image", a.image}, {"--truth", a.truth}});
      !st)
    return st;
  return requireOutputExtension(a.maskOut, {".png"}, "PNG");
}

int runContour(const ContourArgs& a) {
  if (auto st = checkMaskOut(a); !st) return fail(st.message());
  interaction::ContourJobOptions o;
  o.seeds = a.seeds;
  o.size = a.size;
  o.image = a.image;
  o.refine = a.refine;
  o.polygon = a.polygon;
  o.truth = a.truth;
  const auto r = interaction::runContourJob(o);
  if (!r) return fail(r.message());
  if (!a.maskOut.empty()) {
    const auto png = interaction::encodeMaskPng(r->mask);
    if (!png) return fail(a.maskOut + ": " + png.message());
    const std::string_view bytes(reinterpret_cast<const char*>(png->data()), png->size());
    if (auto st = writeFileAtomically(a.maskOut, bytes); !st) return fail(st.message());
  }
  if (a.json)
    std::cout << interaction::contourJson(*r).dump() << '\n';
  else
    std::cout << interaction::contourText(*r);
  return 0;
}

}  // namespace

void registerContour(CLI::App& app, Outcome& outcome) {
  auto args = std::make_shared<ContourArgs>();
  auto* sub = app.add_subcommand(
      "contour", "Closed contour through seed points: area, mask, accuracy (thesis §3.2-3.3)");
  sub->add_option("--seeds", args->seeds, "CSV with a header line, then u,v or u,v,x,y,z per row")
      ->required();
  sub->add_option("--size", args->size, "WxH of the image the seeds belong to")->required();
  sub->add_option("--image", args->image, "frame of that size, for --refine (default: none)");
  sub->add_option("--refine", args->refine,
                  "refine the contour on --image: snake (active contour; default: none, the spline)");
  sub->add_flag("--polygon", args->polygon,
                "join the seeds by straight lines instead of the spline (fig. 3.3.b)");
  sub->add_option("--truth", args->truth,
                  "true mask of that size (non-zero inside): adds IoU, Dice, distances (default: none)");
  sub->add_option("--mask-out", args->maskOut,
                  "write the filled contour: 8-bit PNG, 255 inside (default: not written)");
  sub->add_flag("--json", args->json, "print one JSON object");
  sub->footer("Example: toolsight contour --seeds seeds.csv --size 640x480 --mask-out mask.png --json");
  sub->callback([&outcome, args] { outcome.status = runContour(*args); });
}

}  // namespace ts::cli
