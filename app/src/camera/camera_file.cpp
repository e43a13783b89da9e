#include "app/camera/camera_file.hpp"

#include <cmath>
#include <string>
#include <system_error>

#include "core/atomic_file.hpp"
#include "core/markup_precheck.hpp"

namespace ts::camera {
namespace {

std::string sizeText(const cv::Mat& m) { return std::to_string(m.rows) + "x" + std::to_string(m.cols); }

// Reads a node that is an opencv-matrix or a plain sequence of numbers.
Result<cv::Mat> readMatrix(const cv::FileNode& node, const std::string& where) {
  cv::Mat m;
  try {
    if (node.isSeq()) {
      std::vector<double> values;
      for (const auto& item : node) {
        if (!item.isReal() && !item.isInt()) return makeError(where + ": expected numbers");
        values.push_back(static_cast<double>(item));
      }
      m = cv::Mat(values, true).reshape(1, 1);
    } else if (node.isMap()) {
      // OpenCV allocates rows x cols before it reads data: a size the data does not have is refused first.
      const cv::FileNode rows = node["rows"], cols = node["cols"], data = node["data"];
      if (!rows.isInt() || !cols.isInt() || !data.isSeq() || static_cast<int>(rows) <= 0 ||
          static_cast<int>(cols) <= 0 ||
          static_cast<double>(static_cast<int>(rows)) * static_cast<int>(cols) !=
              static_cast<double>(data.size()))
        return makeError(where + ": rows and cols do not match the data's " + std::to_string(data.size()) +
                         " values");
      node >> m;
    } else {
      return makeError(where + ": expected a matrix");
    }
  } catch (const cv::Exception& e) {
    return makeError(where + ": not a matrix (" + e.err + ")");
  }
  if (m.empty()) return makeError(where + ": expected a matrix, got an empty one");
  if (m.channels() != 1) return makeError(where + ": expected a single-channel matrix");
  cv::Mat d;
  m.convertTo(d, CV_64F);
  return d;
}

Result<double> readNumber(const cv::FileNode& node, const std::string& where) {
  if (!node.isReal() && !node.isInt()) return makeError(where + ": expected a number");
  return static_cast<double>(node);
}

// image_width / image_height: both or neither; neither = the size whose centre
// is the principal point.
Result<cv::Size> readSize(const cv::FileNode& root, const std::string& file) {
  const cv::FileNode wNode = root["image_width"];
  const cv::FileNode hNode = root["image_height"];
  if (wNode.empty() != hNode.empty())
    return makeError(file + ": " + (wNode.empty() ? "image_width" : "image_height") +
                     ": missing (image_width and image_height go together)");
  if (wNode.empty()) return cv::Size(0, 0);
  if (!wNode.isInt() || static_cast<int>(wNode) <= 0)
    return makeError(file + ": image_width: expected a positive integer");
  if (!hNode.isInt() || static_cast<int>(hNode) <= 0)
    return makeError(file + ": image_height: expected a positive integer");
  return cv::Size(static_cast<int>(wNode), static_cast<int>(hNode));
}

// rms and views under ToolSight's names, else under OpenCV samples' names.
Status readStatistics(const cv::FileNode& root, const std::string& file, CameraModel& model) {
  for (const char* key : {"rms", "avg_reprojection_error"}) {
    const cv::FileNode n = root[key];
    if (n.empty()) continue;
    auto v = readNumber(n, file + ": " + key);
    if (!v) return v.error();
    if (!(*v >= 0.0)) return makeError(file + ": " + key + ": expected a non-negative number");
    model.rms = *v;
    break;
  }
  for (const char* key : {"views", "nr_of_frames", "nframes"}) {
    const cv::FileNode n = root[key];
    if (n.empty()) continue;
    if (!n.isInt() || static_cast<int>(n) < 0)
      return makeError(file + ": " + key + ": expected a non-negative integer");
    model.views = static_cast<int>(n);
    break;
  }
  return {};
}

Result<std::optional<FovCircle>> readFov(const cv::FileNode& root, const std::string& file) {
  const cv::FileNode cNode = root["fov_center"];
  const cv::FileNode rNode = root["fov_radius"];
  if (cNode.empty() != rNode.empty())
    return makeError(file + ": " + (cNode.empty() ? "fov_center" : "fov_radius") +
                     ": missing (fov_center and fov_radius go together)");
  if (cNode.empty()) return std::optional<FovCircle>{};
  auto c = readMatrix(cNode, file + ": fov_center");
  if (!c) return c.error();
  if (c->total() != 2)
    return makeError(file + ": fov_center: expected 2 values, got " + std::to_string(c->total()));
  auto r = readNumber(rNode, file + ": fov_radius");
  if (!r) return r.error();
  if (!(*r > 0.0)) return makeError(file + ": fov_radius: expected a positive number");
  return std::optional<FovCircle>{FovCircle{c->at<double>(0), c->at<double>(1), *r}};
}

}  // namespace

cv::Matx33d cameraMatrix(const CameraModel& model) {
  return {model.fx, 0.0, model.cx, 0.0, model.fy, model.cy, 0.0, 0.0, 1.0};
}

cv::Mat distortionCoefficients(const CameraModel& model) {
  if (model.distortion.empty()) return cv::Mat::zeros(1, 4, CV_64F);
  return cv::Mat(model.distortion, true).reshape(1, 1);
}

Result<CameraModel> cameraModelFromMatrices(const cv::Mat& matrix, const cv::Mat& dist, cv::Size imageSize) {
  if (matrix.rows != 3 || matrix.cols != 3)
    return makeError("camera_matrix: expected a 3x3 matrix, got " + sizeText(matrix));
  cv::Mat k;
  matrix.convertTo(k, CV_64F);
  CameraModel model;
  model.fx = k.at<double>(0, 0);
  model.fy = k.at<double>(1, 1);
  model.cx = k.at<double>(0, 2);
  model.cy = k.at<double>(1, 2);
  if (!(model.fx > 0.0) || !(model.fy > 0.0) || !std::isfinite(model.fx) || !std::isfinite(model.fy))
    return makeError("camera_matrix: focal lengths must be positive, got fx " + std::to_string(model.fx) +
                     ", fy " + std::to_string(model.fy));
  if (!std::isfinite(model.cx) || !std::isfinite(model.cy))
    return makeError("camera_matrix: the principal point must be finite");
  if (k.at<double>(0, 1) != 0.0)
    return makeError("camera_matrix: skew is not supported (element (0,1) must be 0, got " +
                     std::to_string(k.at<double>(0, 1)) + ")");
  if (k.at<double>(1, 0) != 0.0 || k.at<double>(2, 0) != 0.0 || k.at<double>(2, 1) != 0.0 ||
      k.at<double>(2, 2) != 1.0)
    return makeError("camera_matrix: expected [fx 0 cx; 0 fy cy; 0 0 1]");
  if (!dist.empty()) {
    if (dist.rows != 1 && dist.cols != 1)
      return makeError("distortion_coefficients: expected a 1xN or Nx1 matrix, got " + sizeText(dist));
    cv::Mat d;
    dist.reshape(1, 1).convertTo(d, CV_64F);
    model.distortion.assign(d.ptr<double>(), d.ptr<double>() + d.cols);
  }
  if (!isDistortionCount(model.distortion.size()))
    return makeError("distortion_coefficients: expected 4, 5, 8, 12 or 14 values, got " +
                     std::to_string(model.distortion.size()));
  for (double c : model.distortion) {
    if (!std::isfinite(c)) return makeError("distortion_coefficients: expected finite values");
  }
  model.width = imageSize.width;
  model.height = imageSize.height;
  return model;
}

Result<CameraModel> loadCameraModel(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return makeError(file + ": no such file");
  if (Status checked = precheckMarkupFile(path); !checked)
    return checked.error();  // FileStorage recurses unbounded
  cv::FileStorage fs;
  try {
    if (!fs.open(file, cv::FileStorage::READ))
      return makeError(file + ": cannot open as an OpenCV FileStorage file");
  } catch (const cv::Exception& e) {
    return makeError(file + ": not a valid OpenCV FileStorage file (" + e.err + ")");
  } catch (const std::exception&) {  // the YAML parser also lets std::length_error through
    return makeError(file + ": not a valid OpenCV FileStorage file");
  }
  const cv::FileNode root = fs.root();
  if (!root.isMap()) return makeError(file + ": expected keys at the top level (camera_matrix, ...)");

  const cv::FileNode kNode = root["camera_matrix"];
  if (kNode.empty()) return makeError(file + ": camera_matrix: missing");
  auto k = readMatrix(kNode, file + ": camera_matrix");
  if (!k) return k.error();
  if (k->rows * k->cols == 9 && k->rows != 3) *k = k->reshape(1, 3);

  const cv::FileNode dNode = root["distortion_coefficients"];
  if (dNode.empty()) return makeError(file + ": distortion_coefficients: missing");
  auto d = readMatrix(dNode, file + ": distortion_coefficients");
  if (!d) return d.error();

  auto size = readSize(root, file);
  if (!size) return size.error();
  auto model = cameraModelFromMatrices(*k, *d, *size);
  if (!model) return makeError(file + ": " + model.message());
  if (size->width == 0) {
    model->width = static_cast<int>(std::lround(2 * model->cx + 1));
    model->height = static_cast<int>(std::lround(2 * model->cy + 1));
    if (model->width <= 0 || model->height <= 0)
      return makeError(file +
                       ": camera_matrix: the principal point gives no image size; give image_width and "
                       "image_height");
  }
  if (auto st = readStatistics(root, file, *model); !st) return st.error();
  auto fov = readFov(root, file);
  if (!fov) return fov.error();
  model->fov = *fov;
  return model;
}

Status saveCameraModel(const CameraModel& model, const std::filesystem::path& path,
                       const std::function<void(cv::FileStorage&)>& extra) {
  std::string text;
  try {
    cv::FileStorage fs(".yml",
                       cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    if (model.width > 0 && model.height > 0) {
      fs << "image_width" << model.width;
      fs << "image_height" << model.height;
    }
    fs << "camera_matrix" << cv::Mat(cameraMatrix(model));
    fs << "distortion_coefficients" << distortionCoefficients(model);
    if (model.rms) fs << "rms" << *model.rms;
    if (model.views) fs << "views" << *model.views;
    if (model.fov) {
      fs << "fov_center" << std::vector<double>{model.fov->cx, model.fov->cy};
      fs << "fov_radius" << model.fov->radius;
    }
    if (extra) extra(fs);
    text = fs.releaseAndGetString();
  } catch (const cv::Exception& e) {
    return makeError(path.string() + ": cannot encode the calibration (" + e.err + ")");
  }
  return writeFileAtomically(path, text);
}

}  // namespace ts::camera
