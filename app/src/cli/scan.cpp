// `toolsight scan info|export|phantom`: DICOM files, series and patient
// folders from the command line (issue 4 §2; library in scans/).
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/cli.hpp"
#include "app/cli_flags.hpp"
#include "core/atomic_file.hpp"
#include "core/output_guard.hpp"
#include "scans/catalogue.hpp"
#include "scans/display.hpp"
#include "scans/phantom.hpp"
#include "scans/scan_image.hpp"
#include "scans/scan_info.hpp"
#include "scans/slice_export.hpp"

namespace ts::cli {
namespace {

namespace fs = std::filesystem;
namespace sc = ts::scans;

int runInfo(const fs::path& path, bool json) {
  if (!sc::isScanFolder(path)) {
    auto im = sc::readScanImage(path);
    if (!im) return fail(im.message());
    const sc::InfoJson j = sc::imageInfo(*im);
    std::cout << (json ? j.dump(2) + '\n' : sc::imageInfoText(j));
    return 0;
  }
  auto cat = sc::scanFolder(path);
  if (!cat) return fail(cat.message());
  const sc::InfoJson j = sc::catalogueInfo(*cat);
  std::cout << (json ? j.dump(2) + '\n' : sc::catalogueInfoText(j));
  return 0;
}

// The image formats `scan export` writes, chosen by the output's extension.
const std::vector<std::string> kExportExtensions{".png", ".jpg", ".jpeg", ".tif", ".tiff", ".bmp"};

// Encodes in the format the output's extension names (checked by runExport).
Status writeImage8(const sc::Image8& img, const fs::path& out) {
  cv::Mat mat(static_cast<int>(img.height), static_cast<int>(img.width),
              img.channels == 3 ? CV_8UC3 : CV_8UC1, const_cast<std::uint8_t*>(img.pixels.data()));
  cv::Mat bgr;
  if (img.channels == 3) {
    cv::cvtColor(mat, bgr, cv::COLOR_RGB2BGR);
  } else {
    bgr = mat;
  }
  std::vector<unsigned char> bytes;
  const std::string ext = out.extension().string();
  if (!cv::imencode(ext, bgr, bytes)) return makeError(out.string() + ": " + ext + " encoding failed");
  return writeFileAtomically(out,
                             std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

int runExport(const fs::path& path, int slice, int frame, bool frameGiven, int seriesIndex,
              const std::string& windowText, const fs::path& out) {
  if (auto st = refuseOutputThatIsInput(out, {{"PATH", path, true}}); !st) return fail(st.message());
  if (auto st = requireOutputExtension(out, kExportExtensions, "an 8-bit image"); !st)
    return fail(st.message());
  sc::SliceRequest request;
  request.slice = static_cast<std::size_t>(slice);
  if (frameGiven) request.frame = static_cast<std::size_t>(frame);
  if (seriesIndex >= 0) request.series = static_cast<std::size_t>(seriesIndex);
  if (!windowText.empty()) {
    auto w = sc::parseWindow(windowText);
    if (!w) return fail("--window: " + w.message());
    request.window = *w;
  }
  auto img = sc::exportSlice(path, request);
  if (!img) return fail(img.message());
  if (auto st = writeImage8(*img, out); !st) return fail(st.message());
  return 0;
}

// The largest slice, frame or series index a flag accepts.
constexpr long long kMaxIndex = 1000000;

int runPhantom(const fs::path& dir) {
  auto files = sc::phantom::write(dir);
  if (!files) return fail(files.message());
  std::cout << "wrote " << files->size() << " files to " << dir.string() << '\n';
  return 0;
}

}  // namespace

void registerScan(CLI::App& app, Outcome& outcome) {
  auto* scan = app.add_subcommand("scan", "Pre-operative scans: DICOM info, slice export, the demo phantom");
  scan->require_subcommand(1);

  struct Args {
    std::string path;
    bool json = false;
    int slice = 0;
    int frame = 0;
    int series = -1;
    std::string window;
    std::string out;
  };
  auto args = std::make_shared<Args>();

  auto* info = scan->add_subcommand(
      "info",
      "Describe a DICOM file, a series folder or a patient folder (series numbered [N] as --series N "
      "picks them)");
  info->add_option("PATH", args->path, "File, folder or DICOMDIR")->required();
  info->add_flag("--json", args->json, "Print JSON");
  info->footer("Example: toolsight scan info patient/ --json");
  info->callback([&outcome, args] { outcome.status = runInfo(args->path, args->json); });

  auto* exp = scan->add_subcommand("export", "Write one windowed 8-bit slice as PNG");
  exp->add_option("PATH", args->path, "File or series folder")->required();
  exp->add_option("--slice", args->slice, "Slice index (series: in increasing position along the normal)")
      ->check(wholeNumber(0, kMaxIndex))
      ->capture_default_str();
  exp->add_option("--frame", args->frame, "Frame of a multi-frame image (not of a volume series)")
      ->check(wholeNumber(0, kMaxIndex))
      ->capture_default_str();
  exp->add_option(
         "--series", args->series,
         "Folder with several series: which one, [N] in scan info (0 = newest: series date, then time; "
         "default: the only series, refused when there are several)")
      ->check(wholeNumber(0, kMaxIndex));
  exp->add_option("--window", args->window, "CENTRE,WIDTH in modality units (default: from the file)");
  exp->add_option("--out", args->out, "Output image: .png, .jpg, .tif or .bmp (the format follows the name)")
      ->required();
  exp->footer("Example: toolsight scan export patient/CT --slice 40 --window 40,400 --out slice.png");
  exp->callback([&outcome, args, exp] {
    outcome.status = runExport(args->path, args->slice, args->frame, exp->count("--frame") > 0, args->series,
                               args->window, args->out);
  });

  registerScanView(scan, outcome);

  auto* ph = scan->add_subcommand("phantom", "Write the demo patient (two CT series, MR, 3 DX) as DICOM");
  ph->add_option("--out", args->out, "Output folder")->required();
  ph->footer("Example: toolsight scan phantom --out patient");
  ph->callback([&outcome, args] { outcome.status = runPhantom(args->out); });
}

}  // namespace ts::cli
