// toolsight calibrate: camera intrinsics from images of a calibration board.
#include <iomanip>
#include <iostream>
#include <memory>
#include <opencv2/calib3d.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/calib/calibration.hpp"
#include "app/calib/frame_source.hpp"
#include "app/calib/thesis_calibration.hpp"
#include "app/camera/camera_file.hpp"
#include "app/cli.hpp"
#include "app/cli_flags.hpp"
#include "core/log.hpp"
#include "core/output_guard.hpp"

namespace ts::cli {
namespace {

struct CalibrateArgs {
  std::string pattern = "chessboard";
  std::string board = "9x6";
  double squareMm = 0.0;
  std::string method = "opencv";
  std::string out;
  std::string depths;  // comma-separated mm, one per image
  std::string white;   // thesis: white-background shot for the image centre
  int every = 1;
  bool fixK3 = false;
  std::vector<std::string> inputs;
};

std::string num(double v, int precision, int width = 0, bool plus = false) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision);
  if (plus) s << std::showpos;
  s << std::setw(width) << v;
  return s.str();
}

void printModel(const std::string& title, const camera::CameraModel& m) {
  std::cout << title << ": fx " << num(m.fx, 2) << "  fy " << num(m.fy, 2) << "  cx " << num(m.cx, 2)
            << "  cy " << num(m.cy, 2);
  if (!m.distortion.empty())
    std::cout << "  k1 " << num(m.distortion[0], 4) << "  k2 " << num(m.distortion[1], 4);
  if (m.rms) std::cout << "  rms " << num(*m.rms, 3) << " px";
  if (m.views) std::cout << "  views " << *m.views;
  std::cout << '\n';
  if (m.fov)
    std::cout << "  field of view: circle centre (" << num(m.fov->cx, 2) << ", " << num(m.fov->cy, 2)
              << ") radius " << num(m.fov->radius, 2) << " px\n";
}

Result<std::vector<double>> parseDepths(const std::string& text) {
  std::vector<double> depths;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double z = 0.0;
    try {
      z = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size()) return makeError("--depths: '" + item + "' is not a depth in mm");
    depths.push_back(z);
  }
  return depths;
}

// --method thesis: writes the thesis's model, prints its pixel→mm table and
// OpenCV's result on the same images beside it.
int runThesis(const calib::CalibrationViews& views, const std::vector<double>& depths, const cv::Mat& white,
              calib::OpenCvCalibrationOptions options, const std::string& out) {
  auto result = calib::calibrateThesis(views, depths, white);
  if (!result) return fail(result.message());
  const auto& table = result->table;
  auto s = camera::saveCameraModel(result->model, out, [&](cv::FileStorage& fs) {
    // Figure 2.13: the pixel → mm factor per depth.
    std::vector<double> depth;
    std::vector<double> mmPerPx;
    for (const auto& row : table) {
      depth.push_back(row.depthMm);
      mmPerPx.push_back(row.mmPerPx);
    }
    fs << "thesis_depth_mm" << depth;
    fs << "thesis_mm_per_px" << mmPerPx;
  });
  if (!s) return fail(s.message());
  if (!result->centreFromFov)
    log::warn(
        "no circular field of view found; the thesis method used the image centre as the principal point");
  std::cout << "depth_mm  spacing_px  spacing_mm  mm_per_px  focal_px  view\n";
  for (const auto& row : table)
    std::cout << num(row.depthMm, 1, 8) << "  " << num(row.spacingPx, 3, 10) << "  "
              << num(row.spacingMm, 3, 10) << "  " << num(row.mmPerPx, 5, 9) << "  " << num(row.focalPx, 2, 8)
              << "  " << row.view << '\n';
  printModel("thesis", result->model);
  // The same images through OpenCV's method, for comparison (not written).
  options.detectFov = false;
  auto cvModel = calib::calibrateOpenCv(views, options);
  if (cvModel) {
    printModel("opencv", *cvModel);
    const auto& t = result->model;
    std::cout << "thesis - opencv: fx " << num(t.fx - cvModel->fx, 2, 0, true) << " ("
              << num(100.0 * (t.fx - cvModel->fx) / cvModel->fx, 2, 0, true) << " %)  fy "
              << num(t.fy - cvModel->fy, 2, 0, true) << " ("
              << num(100.0 * (t.fy - cvModel->fy) / cvModel->fy, 2, 0, true) << " %)  cx "
              << num(t.cx - cvModel->cx, 2, 0, true) << "  cy " << num(t.cy - cvModel->cy, 2, 0, true)
              << " px\n";
  } else {
    std::cout << "opencv: not comparable on these images (" << cvModel.message() << ")\n";
  }
  std::cout << "wrote " << out << " (thesis method, " << views.views().size() << " of " << views.frameCount()
            << " images used)\n";
  return 0;
}

// --out: OpenCV YAML (what track and sim read), never one of the images.
Status checkOutput(const CalibrateArgs& args) {
  std::vector<NamedInput> inputs{{"--white", args.white}};
  for (const std::string& image : args.inputs) inputs.push_back({"images", image});
  if (auto st = refuseOutputThatIsInput(args.out, inputs); !st) return st;
  if (auto st = requireOutputExtension(args.out, {".yml", ".yaml"}, "OpenCV YAML"); !st) return st;
  return prepareFileOutput(args.out);
}

int run(const CalibrateArgs& args) {
  if (auto st = checkOutput(args); !st) return fail(st.message());
  auto kind = calib::parsePatternKind(args.pattern);
  if (!kind) return fail(kind.message());
  auto size = calib::parseBoardSize(args.board);
  if (!size) return fail(size.message());
  if (*kind == calib::PatternKind::Chessboard && (size->width < 3 || size->height < 3))
    return fail("--board: a chessboard needs at least 3x3 inner corners, got " + args.board);
  if (args.method != "opencv" && args.method != "thesis")
    return fail("--method: expected opencv or thesis, got '" + args.method + "'");
  const bool thesis = args.method == "thesis";
  if (thesis && args.depths.empty())
    return fail("--method thesis needs --depths (one depth in mm per image)");
  if (!thesis && (!args.depths.empty() || !args.white.empty()))
    return fail("--depths and --white are only used by --method thesis");
  auto depths = parseDepths(args.depths);
  if (!depths) return fail(depths.message());

  calib::BoardSpec board;
  board.kind = *kind;
  board.cols = size->width;
  board.rows = size->height;
  board.squareMm = args.squareMm;
  calib::CalibrationViews views(board);
  const std::string patternText = std::string(calib::patternName(board.kind)) + " " + args.board;
  auto status =
      calib::forEachInputFrame(args.inputs, args.every, [&](const std::string& name, const cv::Mat& image) {
        const std::size_t before = views.skipped().size();
        auto s = views.add(name, image);
        if (s && views.skipped().size() > before)
          log::warn(name + ": " + patternText + " not found, skipped");
        return s;
      });
  if (!status) return fail(status.message());

  calib::OpenCvCalibrationOptions options;
  if (args.fixK3) options.flags |= cv::CALIB_FIX_K3;
  if (!thesis) {
    auto model = calib::calibrateOpenCv(views, options);
    if (!model) return fail(model.message());
    if (auto s = camera::saveCameraModel(*model, args.out); !s) return fail(s.message());
    printModel("opencv", *model);
    std::cout << "wrote " << args.out << " (" << views.views().size() << " of " << views.frameCount()
              << " images used)\n";
    return 0;
  }

  cv::Mat white;
  if (!args.white.empty()) {
    auto s = calib::forEachInputFrame({args.white}, 1, [&](const std::string&, const cv::Mat& image) {
      if (white.empty()) white = image;
      return Status{};
    });
    if (!s) return fail("--white: " + s.message());
  }
  return runThesis(views, *depths, white, options, args.out);
}

}  // namespace

void registerCalibrate(CLI::App& app, Outcome& outcome) {
  auto args = std::make_shared<CalibrateArgs>();
  auto* sub = app.add_subcommand("calibrate",
                                 "Camera intrinsics (and the scope's FOV circle) from images of a board");
  // Numbers are checked as they are parsed (app/cli_flags.hpp), the rest in run(): either way one "error:"
  // line.
  sub->add_option("--pattern", args->pattern, "chessboard | circles | asymmetric-circles")->required();
  sub->add_option("--board", args->board, "COLSxROWS: inner corners (chessboard) or dots (circle grids)")
      ->required();
  sub->add_option("--square", args->squareMm, "square size / dot spacing in mm")
      ->required()
      ->check(positiveNumber(1000));
  sub->add_option("--method", args->method, "opencv (calibrateCamera) | thesis (thesis §2.2)")
      ->capture_default_str();
  sub->add_option("--depths", args->depths,
                  "thesis method: depth in mm of the grid in each image, e.g. 30,40,50 (default: none; "
                  "needed by --method thesis)");
  sub->add_option("--white", args->white,
                  "thesis method: image of a white background for the image centre (default: the mean of the "
                  "grid images)");
  sub->add_option("--every", args->every, "videos: use every n-th frame")
      ->check(wholeNumber(1, 1000000))
      ->capture_default_str();
  sub->add_flag("--fix-k3", args->fixK3, "estimate k1, k2, p1, p2 only (k3 = 0)");
  sub->add_option("--out", args->out, "output calibration file (OpenCV YAML)")->required();
  sub->add_option("INPUT", args->inputs, "image files, directories (sorted by name) or video files")
      ->required();
  sub->footer(
      "Example: toolsight calibrate board_images/ --pattern chessboard --board 9x6 --square 5 --out "
      "camera.yml");
  sub->callback([&outcome, args] { outcome.status = run(*args); });
}

}  // namespace ts::cli
