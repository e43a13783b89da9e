#include "app/calib/board.hpp"

#include <charconv>

namespace ts::calib {

Result<PatternKind> parsePatternKind(std::string_view text) {
  if (text == "chessboard") return PatternKind::Chessboard;
  if (text == "circles") return PatternKind::Circles;
  if (text == "asymmetric-circles") return PatternKind::AsymmetricCircles;
  return makeError("--pattern: expected chessboard, circles or asymmetric-circles, got '" +
                   std::string(text) + "'");
}

std::string_view patternName(PatternKind kind) {
  switch (kind) {
    case PatternKind::Chessboard:
      return "chessboard";
    case PatternKind::Circles:
      return "circles";
    case PatternKind::AsymmetricCircles:
      return "asymmetric-circles";
  }
  return "?";
}

Result<cv::Size> parseBoardSize(std::string_view text) {
  const auto bad = [&] {
    return makeError("--board: expected COLSxROWS such as 9x6, got '" + std::string(text) + "'");
  };
  const auto x = text.find('x');
  if (x == std::string_view::npos) return bad();
  int cols = 0;
  int rows = 0;
  const auto a = std::from_chars(text.data(), text.data() + x, cols);
  const auto b = std::from_chars(text.data() + x + 1, text.data() + text.size(), rows);
  if (a.ec != std::errc() || a.ptr != text.data() + x || b.ec != std::errc() ||
      b.ptr != text.data() + text.size())
    return bad();
  if (cols < 2 || rows < 2 || cols > 100 || rows > 100)
    return makeError("--board: each dimension must be between 2 and 100, got '" + std::string(text) + "'");
  return cv::Size(cols, rows);
}

std::vector<cv::Point3f> boardPoints(const BoardSpec& board) {
  std::vector<cv::Point3f> points;
  points.reserve(static_cast<std::size_t>(board.cols * board.rows));
  const auto s = static_cast<float>(board.squareMm);
  for (int i = 0; i < board.rows; ++i) {
    for (int j = 0; j < board.cols; ++j) {
      const float x = board.kind == PatternKind::AsymmetricCircles ? static_cast<float>(2 * j + i % 2) * s
                                                                   : static_cast<float>(j) * s;
      points.emplace_back(x, static_cast<float>(i) * s, 0.0F);
    }
  }
  return points;
}

double rowPitchMm(const BoardSpec& board) {
  return board.kind == PatternKind::AsymmetricCircles ? 2.0 * board.squareMm : board.squareMm;
}

}  // namespace ts::calib
