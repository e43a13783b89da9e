#pragma once
// Calibration boards, in OpenCV's conventions so that the detectors and the
// renderer agree:
//   chessboard          cols x rows INNER corners, corner (i, j) at (j*s, i*s)
//   circles             cols x rows dots, dot (i, j) at (j*s, i*s)
//   asymmetric-circles  cols x rows dots (OpenCV's patternSize), dot (i, j) at
//                       ((2j + i mod 2)*s, i*s): s is the spacing between
//                       diagonal neighbours' rows, each row is 2s apart in x.
// s = squareMm; point (i, j) is row i, column j; the board is the z = 0 plane.
#include <opencv2/core.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.hpp"

namespace ts::calib {

enum class PatternKind { Chessboard, Circles, AsymmetricCircles };

struct BoardSpec {
  PatternKind kind = PatternKind::Chessboard;
  int cols = 9;
  int rows = 6;
  double squareMm = 10.0;
  // Dot radius as a fraction of squareMm (circle grids only).
  double dotRadiusFraction = 0.3;
};

// "chessboard" | "circles" | "asymmetric-circles".
Result<PatternKind> parsePatternKind(std::string_view text);
std::string_view patternName(PatternKind kind);
// "9x6" → {9, 6}; each 2..100 (findChessboardCorners needs 3 or more: checked by the caller).
Result<cv::Size> parseBoardSize(std::string_view text);

// The board points in board coordinates (mm, z = 0), in detector order.
std::vector<cv::Point3f> boardPoints(const BoardSpec& board);
// Distance between neighbouring points along a row (mm): s, or 2s for asymmetric grids.
double rowPitchMm(const BoardSpec& board);

}  // namespace ts::calib
