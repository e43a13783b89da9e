// Text table and CSV file of the cube measurement report (thesis table 3.4).
#include <optional>

#include "app/report/cube_ruler.hpp"
#include "app/sim/motion_script.hpp"
#include "core/atomic_file.hpp"
#include "printf_format.hpp"

namespace ts::report {

namespace {

std::optional<ThesisCubeRow> thesisCubeRowAt(int depthMm) {
  for (const ThesisCubeRow& t : thesisTable34())
    if (t.depthMm == depthMm) return t;
  return std::nullopt;
}

std::string verdict(const CubeRulerRow& r, double sideMm) {
  if (!r.grabbedCentre) return "not grabbed";
  if (!r.placed()) return "let go: " + r.releaseReason;
  return r.withinTolerance(sideMm) ? "met" : "missed";
}

}  // namespace

const std::array<ThesisCubeRow, 6>& thesisTable34() {
  static const std::array<ThesisCubeRow, 6> rows{
      {{50, 30, 30}, {60, 30, 30}, {70, 30, 30}, {80, 30, 30}, {90, 29.5, 29.5}, {100, 29.5, 29.5}}};
  return rows;
}

std::string formatCubeRulerReport(const CubeRulerReport& report) {
  const CubeRulerOptions& o = report.options;
  const CubeRulerTimeline tl;
  const int ss = sim::SceneOptions{}.supersample;
  std::string s;
  s += "Cube measurement: thesis table 3.4 (section 3.5.4) in the simulated endoscope\n";
  s += fmt("%dx%d, fx = fy = %.0f px, noise sigma %.1f, render %dx%d supersample x %d passes, %.0f fps, %s\n",
           o.width, o.height, camera::defaultCamera(o.width, o.height).fx, o.noiseSigma, ss, ss,
           o.subpixelPasses, o.fps, o.jaws ? "with jaws" : "without jaws");
  s +=
      fmt("protocol: a %.1f mm cube grabbed at its centre (the tip on its far face, through the image "
          "radius),\n",
          o.cubeSideMm);
  s +=
      fmt("carried (%.0f, %.0f, %.0f) mm onto an L of two rulers (%.1f-%.1f s), the tracked tip ending in "
          "their plane;\n",
          o.bringMm.x(), o.bringMm.y(), o.bringMm.z(), tl.carryFromS, tl.carryToS);
  s += "the ruler read under the released cube's far edges (4-5 along x, 4-7 along y) through the camera\n";
  s += fmt("target: |length - %.0f| <= %.2f mm at every depth, x and y\n\n", o.cubeSideMm,
           kCubeRulerToleranceMm);
  s += "depth  far_face  tip_err_z | length_x  length_y   err_x   err_y | thesis_x thesis_y | target\n";
  for (const CubeRulerRow& r : report.rows) {
    s += fmt("%5d %9.3f %+10.3f | %8.3f %9.3f %+7.3f %+7.3f |", r.depthMm, r.farFaceDepthMm, r.tipErrorMm.z(),
             r.lengthXMm, r.lengthYMm, r.lengthXMm - o.cubeSideMm, r.lengthYMm - o.cubeSideMm);
    if (const auto t = thesisCubeRowAt(r.depthMm))
      s += fmt(" %8.1f %8.1f | ", t->lengthXMm, t->lengthYMm);
    else
      s += "        -        - | ";
    s += verdict(r, o.cubeSideMm) + "\n";
  }
  s += "\nfar_face: the released cube's far face depth, mm; tip_err_z: tracker state - truth on the last "
       "frame held, mm\n";
  return s;
}

Status writeCubeRulerCsv(const CubeRulerReport& report, const std::filesystem::path& dir) {
  std::string csv =
      "depth_mm,grabbed_centre,release_reason,far_face_depth_mm,tip_err_x_mm,tip_err_y_mm,tip_err_z_mm,"
      "length_x_mm,length_y_mm,thesis_x_mm,thesis_y_mm,tolerance_mm\n";
  for (const CubeRulerRow& r : report.rows) {
    csv += fmt("%d,%d,%s,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,", r.depthMm, r.grabbedCentre ? 1 : 0,
               r.releaseReason.c_str(), r.farFaceDepthMm, r.tipErrorMm.x(), r.tipErrorMm.y(),
               r.tipErrorMm.z(), r.lengthXMm, r.lengthYMm);
    if (const auto t = thesisCubeRowAt(r.depthMm))
      csv += fmt("%g,%g,", t->lengthXMm, t->lengthYMm);
    else
      csv += ",,";
    csv += fmt("%g\n", kCubeRulerToleranceMm);
  }
  return writeFileAtomically(dir / "cube_ruler.csv", csv);
}

}  // namespace ts::report
