#pragma once
// `toolsight contour`: a contour through seeds read from a CSV file, measured
// and optionally refined and compared with a true mask. Everything but the
// argument parsing and the final file write lives here, so the checks and
// their one-line messages are tested in-process. Nothing is written by
// runContourJob: the CLI writes the mask only after it has succeeded.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/interaction/active_contour.hpp"
#include "app/interaction/contour_metrics.hpp"
#include "core/result.hpp"

namespace ts::interaction {

struct ContourJobOptions {
  std::filesystem::path seeds;  // CSV: a header line, then u,v or u,v,x,y,z per row
  std::string size;             // "WxH", the image the seeds' pixels belong to
  std::filesystem::path image;  // optional frame for --refine (must be WxH)
  std::string refine;           // "" or "snake"
  bool polygon = false;         // straight-line join instead of the spline
  std::filesystem::path truth;  // optional true mask (WxH, non-zero inside)
  double spacingPx = 1.0;       // dense contour sampling
  ActiveContourParams snake;
};

struct SeedTable {
  Polyline2 px;
  Polyline3 mm;  // empty unless every row has x,y,z
};

struct ContourJobResult {
  std::size_t seeds = 0;
  Polyline2 contourPx;            // dense, closed
  cv::Mat mask;                   // CV_8UC1 WxH, 255 inside
  double areaPx = 0;              // pixel count of the mask (thesis §3.3.1)
  double polygonAreaPx = 0;       // shoelace area of the dense contour
  std::optional<double> areaMm2;  // with 3D seeds: the seeds' curve on their best-fit plane
  bool refined = false;           // areaPx is the snake's curve; areaMm2 is still the seeds' curve
  std::optional<RegionComparison> truth;
};

// "WxH" with W, H positive integers; errors name "--size".
Result<cv::Size> parseImageSize(std::string_view text);
// `name` prefixes every message ("seeds.csv: line 3: ...").
Result<SeedTable> parseSeedsCsv(std::string_view text, const std::string& name, cv::Size size);
Result<ContourJobResult> runContourJob(const ContourJobOptions& options);
// {"seeds", "area_px", "area_mm2"?, "area_polygon_px", truth fields?}
nlohmann::ordered_json contourJson(const ContourJobResult& result);
// The same, one "key: value" line each.
std::string contourText(const ContourJobResult& result);
// The mask as PNG bytes (8-bit, one channel).
Result<std::vector<unsigned char>> encodeMaskPng(const cv::Mat& mask);

}  // namespace ts::interaction
