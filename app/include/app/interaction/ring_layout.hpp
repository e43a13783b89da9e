#pragma once
// Geometry of the menus: the scope's circular field of view, polar
// coordinates of a tip about its centre, and N equal annular sectors with
// hysteresis at their borders (docs/MENUS.md). Angles in the image convention
// of gfx::Overlay: degrees, 0 = +x (right), 90 = +y (down), clockwise on screen.
#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <optional>

namespace ts::interaction {

// The circular field of view: the calibration's fov_center / fov_radius.
struct FovCircle {
  Eigen::Vector2d centre{0, 0};  // px
  double radius = 0;             // px

  // Without a calibrated circle: the circle inscribed in a width×height image
  // (pixel (0,0) is the centre of the top-left pixel).
  static FovCircle inscribed(int width, int height);
};

struct Polar {
  double r = 0;    // px from the FOV centre
  double deg = 0;  // [0, 360), image convention
};

Polar toPolar(const FovCircle& fov, const Eigen::Vector2d& px);

// The angle wrapped into [0, 360).
double wrapDeg(double deg);

// The point at this angle and distance from the FOV centre.
Eigen::Vector2d pointAtDeg(const FovCircle& fov, double deg, double radius);

// N equal sectors of the annulus innerR ≤ r ≤ outerR, sector 0 centred at
// firstCentreDeg and the others following clockwise on screen.
class SectorLayout {
 public:
  static constexpr double kUnbounded = std::numeric_limits<double>::infinity();

  SectorLayout(std::size_t count, double firstCentreDeg, double innerR, double outerR);

  [[nodiscard]] std::size_t count() const { return count_; }
  [[nodiscard]] double widthDeg() const { return 360.0 / static_cast<double>(count_); }
  [[nodiscard]] double centreDeg(std::size_t i) const;
  [[nodiscard]] double startDeg(std::size_t i) const { return centreDeg(i) - widthDeg() / 2; }
  [[nodiscard]] double endDeg(std::size_t i) const { return centreDeg(i) + widthDeg() / 2; }
  [[nodiscard]] double innerR() const { return innerR_; }
  [[nodiscard]] double outerR() const { return outerR_; }

  // The sector holding the point, or nullopt outside the annulus. With a
  // current sector the borders move outwards: the point stays in `current`
  // while it is within hysteresisDeg of the sector's angular span and within
  // hysteresisPx of the annulus, so noise at a border neither flips sectors
  // nor drops out of the band. Without one the plain borders apply.
  [[nodiscard]] std::optional<std::size_t> locate(const Polar& p, std::optional<std::size_t> current,
                                                  double hysteresisDeg, double hysteresisPx) const;

  // A point at the sector's mid angle and the given radius (labels, status).
  [[nodiscard]] Eigen::Vector2d pointAt(const FovCircle& fov, std::size_t i, double radius) const;

 private:
  std::size_t count_;
  double firstCentreDeg_;
  double innerR_;
  double outerR_;
};

}  // namespace ts::interaction
