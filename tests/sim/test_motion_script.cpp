// Motion script parsing, its errors, interpolation, and the truth geometry (no Vulkan).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

#include "app/sim/motion_script.hpp"
#include "app/sim/scene_meshes.hpp"
#include "app/sim/simulator.hpp"
#include "app/toml_document.hpp"
#include "app/vision/tool_spec.hpp"

namespace ts::sim {
namespace {

constexpr const char* kExample = R"(
duration_s = 6.0
fps = 30
width = 640
height = 480
[[tool]]
name = "grasper"               # must match a tool in tools.toml (colour, diameter)
keyframes = [
  { t = 0.0, tip = [0.0, 0.0, 70.0], entry = [-60.0, -40.0, 0.0], jaw_deg = 0.0, switch = [false, false] },
  { t = 1.5, tip = [10.0, 5.0, 60.0], entry = [-60.0, -40.0, 0.0], jaw_deg = 30.0, switch = [true, false] },
]
)";

// `text` with one substitution, to produce each error.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}
std::string variant(const std::string& from, const std::string& to) { return replaced(kExample, from, to); }

std::string errorOf(const std::string& text) {
  auto r = parseMotionScript(text, "move.toml");
  EXPECT_FALSE(r.ok());
  return r.ok() ? std::string() : r.message();
}

TEST(MotionScript, ParsesTheIssueExample) {
  auto r = parseMotionScript(kExample, "move.toml");
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_DOUBLE_EQ(r->durationS, 6.0);
  EXPECT_DOUBLE_EQ(r->fps, 30.0);
  EXPECT_EQ(r->width, 640);
  EXPECT_EQ(r->height, 480);
  EXPECT_EQ(r->frameCount(), 180);
  ASSERT_EQ(r->tools.size(), 1u);
  const ToolTrack& t = r->tools[0];
  EXPECT_EQ(t.name, "grasper");
  ASSERT_EQ(t.keyframes.size(), 2u);
  EXPECT_EQ(t.keyframes[1].tip, Eigen::Vector3d(10, 5, 60));
  EXPECT_EQ(t.keyframes[1].entry, Eigen::Vector3d(-60, -40, 0));
  EXPECT_DOUBLE_EQ(t.keyframes[1].jawDeg, 30.0);
  EXPECT_TRUE(t.keyframes[1].switches[0]);
  EXPECT_FALSE(t.keyframes[1].switches[1]);
  // Defaults of the scene knobs.
  EXPECT_DOUBLE_EQ(r->scene.noiseSigma, 2.0);
  EXPECT_EQ(r->scene.motionBlur, 1);
}

TEST(MotionScript, SceneKnobs) {
  auto r = parseMotionScript(
      std::string(kExample) + "[scene]\nnoise_sigma = 0.5\nmotion_blur = 4\nseed = 9\ntissue = false\n",
      "move.toml");
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_DOUBLE_EQ(r->scene.noiseSigma, 0.5);
  EXPECT_EQ(r->scene.motionBlur, 4);
  EXPECT_EQ(r->scene.seed, 9u);
  EXPECT_FALSE(r->scene.tissue);
  EXPECT_EQ(errorOf(std::string(kExample) + "[scene]\nnoise = 1.0\n"),
            "move.toml: scene: noise: unknown key");
  EXPECT_EQ(errorOf(std::string(kExample) + "[scene]\nmotion_blur = 0\n"),
            "move.toml: scene: motion_blur: value 0 out of range [1, 32]");
  EXPECT_EQ(r->scene.subpixelPasses, 1);
  auto four = parseMotionScript(std::string(kExample) + "[scene]\nsubpixel_passes = 4\n", "move.toml");
  ASSERT_TRUE(four.ok()) << four.message();
  EXPECT_EQ(four->scene.subpixelPasses, 4);
  EXPECT_EQ(errorOf(std::string(kExample) + "[scene]\nsubpixel_passes = 3\n"),
            "move.toml: scene: subpixel_passes: value 3 is not 1, 2, 4 or 8");
  EXPECT_EQ(errorOf(std::string(kExample) + "[scene]\nsubpixel_passes = 2.0\n"),
            "move.toml: scene: subpixel_passes: expected an integer");
}

TEST(MotionScript, BreathingAndVeinKnobs) {
  auto r =
      parseMotionScript(std::string(kExample) +
                            "[scene]\nbreathing_mm = 3.5\nbreathing_hz = 0.4\nvein_rgb = [0.3, 0.4, 0.7]\n"
                            "vein_strength = 0.8\n",
                        "move.toml");
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_DOUBLE_EQ(r->scene.breathingMm, 3.5);
  EXPECT_DOUBLE_EQ(r->scene.breathingHz, 0.4);
  EXPECT_EQ(r->scene.veinRgb, Eigen::Vector3d(0.3, 0.4, 0.7));
  EXPECT_DOUBLE_EQ(r->scene.veinStrength, 0.8);
  EXPECT_EQ(errorOf(std::string(kExample) + "[scene]\nvein_rgb = [0.3, 0.4, 1.5]\n"),
            "move.toml: scene: vein_rgb: values must lie in [0, 1]");
  EXPECT_EQ(errorOf(std::string(kExample) + "[scene]\nvein_rgb = [0.3, 0.4]\n"),
            "move.toml: scene: vein_rgb: expected 3 numbers, got 2");
  EXPECT_EQ(errorOf(std::string(kExample) + "[scene]\nbreathing_mm = -1\n"),
            "move.toml: scene: breathing_mm: value -1 out of range [0, 50]");
}

TEST(MotionScript, ErrorsNameFileToolKeyframeAndKey) {
  EXPECT_EQ(errorOf(variant("jaw_deg = 30.0", "jaw = 30.0")),
            "move.toml: tool 0 'grasper': keyframe 1: jaw: unknown key");
  EXPECT_EQ(errorOf(variant(", entry = [-60.0, -40.0, 0.0], jaw_deg = 0.0", ", jaw_deg = 0.0")),
            "move.toml: tool 0 'grasper': keyframe 0: entry: missing");
  EXPECT_EQ(errorOf(variant("t = 1.5", "t = 0.0")),
            "move.toml: tool 0 'grasper': keyframe 1: t: must increase (0 after 0)");
  EXPECT_EQ(errorOf(variant("tip = [10.0, 5.0, 60.0]", "tip = [10.0, 5.0]")),
            "move.toml: tool 0 'grasper': keyframe 1: tip: expected 3 numbers, got 2");
  EXPECT_EQ(errorOf(variant("switch = [true, false]", "switch = [true]")),
            "move.toml: tool 0 'grasper': keyframe 1: switch: expected an array of 2 booleans");
  EXPECT_EQ(errorOf(variant("tip = [10.0, 5.0, 60.0]", "tip = [10.0, \"a\", 60.0]")),
            "move.toml: tool 0 'grasper': keyframe 1: tip: element 1 is not a number");
  EXPECT_EQ(errorOf(variant("fps = 30", "fps = 30\nspeed = 2")), "move.toml: speed: unknown key");
  EXPECT_EQ(errorOf(variant("duration_s = 6.0", "")), "move.toml: duration_s: missing");
  EXPECT_EQ(errorOf(variant("width = 640", "width = 64.5")), "move.toml: width: expected an integer");
  EXPECT_EQ(errorOf(variant("name = \"grasper\"", "name = \"grasper\"\ncolour = 1")),
            "move.toml: tool 0 'grasper': colour: unknown key");
  EXPECT_EQ(errorOf(variant("name = \"grasper\"", "")), "move.toml: tool 0: name: missing");
  const std::string syntax = errorOf("duration_s = = 1");
  EXPECT_EQ(syntax.rfind("move.toml:1: ", 0), 0u) << syntax;
}

TEST(MotionScript, LinearInterpolationHeldOutside) {
  auto r = parseMotionScript(kExample, "move.toml");
  ASSERT_TRUE(r.ok()) << r.message();
  const ToolTrack& t = r->tools[0];
  const Keyframe mid = poseAt(t, 0.75);
  EXPECT_NEAR(mid.tip.x(), 5.0, 1e-12);
  EXPECT_NEAR(mid.tip.y(), 2.5, 1e-12);
  EXPECT_NEAR(mid.tip.z(), 65.0, 1e-12);
  EXPECT_NEAR(mid.jawDeg, 15.0, 1e-12);
  EXPECT_FALSE(mid.switches[0]);  // switches step at their keyframe
  const Keyframe q = poseAt(t, 0.3);
  EXPECT_NEAR(q.tip.z(), 70.0 - 10.0 * 0.2, 1e-12);
  const Keyframe after = poseAt(t, 5.0);
  EXPECT_EQ(after.tip, Eigen::Vector3d(10, 5, 60));
  EXPECT_TRUE(after.switches[0]);
  EXPECT_EQ(poseAt(t, -1.0).tip, Eigen::Vector3d(0, 0, 70));
  EXPECT_TRUE(poseAt(t, 1.5).switches[0]);
}

constexpr const char* kProps = R"(
[[prop]]
shape = "box"
centre = [0.0, 0.0, 120.0]
axis = [0.0, 0.0, 2.0]
x_axis = [1.0, 0.0, 0.0]
size = [90.0, 60.0, 2.0]
rgb = [0.92, 0.92, 0.92]
[[prop]]
shape = "disc"
centre = [5.0, -3.0, 119.0]
size = [9.0, 0.0, 0.0]
rgb = [0.05, 0.05, 0.05]
[[prop]]
shape = "cylinder"
centre = [0.0, 20.0, 100.0]
axis = [0.0, 1.0, 0.0]
size = [4.0, 0.0, 30.0]
)";

TEST(MotionScript, PropTables) {
  auto r = parseMotionScript(std::string(kExample) + kProps, "move.toml");
  ASSERT_TRUE(r.ok()) << r.message();
  ASSERT_EQ(r->props.size(), 3u);
  const Prop& box = r->props[0];
  EXPECT_EQ(box.shape, Prop::Shape::Box);
  EXPECT_EQ(box.centre, Eigen::Vector3d(0, 0, 120));
  EXPECT_EQ(box.axis, Eigen::Vector3d(0, 0, 1));  // normalised
  EXPECT_EQ(box.xAxis, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(box.size, Eigen::Vector3d(90, 60, 2));
  EXPECT_EQ(box.rgb, Eigen::Vector3d(0.92, 0.92, 0.92));
  EXPECT_EQ(r->props[1].shape, Prop::Shape::Disc);
  EXPECT_EQ(r->props[1].axis, Eigen::Vector3d(0, 0, 1));  // default
  EXPECT_EQ(r->props[2].shape, Prop::Shape::Cylinder);
  EXPECT_EQ(r->props[2].rgb, Prop{}.rgb);  // default albedo
  // A static scene: props without any tool.
  auto still = parseMotionScript(std::string("duration_s = 1\nfps = 1\nwidth = 64\nheight = 48\n") + kProps,
                                 "board.toml");
  ASSERT_TRUE(still.ok()) << still.message();
  EXPECT_TRUE(still->tools.empty());
  EXPECT_EQ(still->props.size(), 3u);
}

TEST(MotionScript, PropErrorsNameFileIndexAndKey) {
  const auto prop = [](const std::string& from, const std::string& to) {
    return errorOf(std::string(kExample) + replaced(kProps, from, to));
  };

  struct Case {
    const char* from;
    const char* to;
    const char* error;
  };
  const Case cases[] = {
      {"shape = \"disc\"", "shape = \"sphere\"",
       "move.toml: prop 1: shape: expected \"cylinder\", \"box\" or \"disc\""},
      {"shape = \"box\"", "shape = \"box\"\ncolour = 1", "move.toml: prop 0: colour: unknown key"},
      {"centre = [5.0, -3.0, 119.0]", "", "move.toml: prop 1: centre: missing"},
      {"axis = [0.0, 0.0, 2.0]", "axis = [0.0, 0.0, 0.0]",
       "move.toml: prop 0: axis: must not be the zero vector"},
      {"x_axis = [1.0, 0.0, 0.0]", "x_axis = [0.0, 0.0, -3.0]",
       "move.toml: prop 0: x_axis: must not be parallel to axis"},
      {"size = [9.0, 0.0, 0.0]", "size = [0.0, 0.0, 0.0]",
       "move.toml: prop 1: size: disc: the diameter (first element) must be > 0 (mm)"},
      {"size = [4.0, 0.0, 30.0]", "size = [4.0, 0.0]", "move.toml: prop 2: size: expected 3 numbers, got 2"},
      {"size = [4.0, 0.0, 30.0]", "size = [4.0, 0.0, 0.0]",
       "move.toml: prop 2: size: cylinder: diameter and length (first, third) must be > 0 (mm)"},
      {"rgb = [0.05, 0.05, 0.05]", "rgb = [0.05, 1.5, 0.05]",
       "move.toml: prop 1: rgb: values must lie in [0, 1]"},
  };
  for (const Case& c : cases) EXPECT_EQ(prop(c.from, c.to), c.error) << c.to;
  EXPECT_EQ(errorOf("prop = 3\n" + std::string(kExample)), "move.toml: prop: expected [[prop]] tables");
}

TEST(MotionScript, FlashTables) {
  const std::string flash =
      "[[flash]]\ntool = \"grasper\"\nframe = 12\nradius_breadths = 0.4\noffset_breadths = -0.2\npeak = "
      "500\n";
  auto r = parseMotionScript(std::string(kExample) + flash + "[[flash]]\ntool = \"grasper\"\nframe = 3\n",
                             "move.toml");
  ASSERT_TRUE(r.ok()) << r.message();
  ASSERT_EQ(r->flashes.size(), 2u);
  EXPECT_EQ(r->flashes[0].tool, "grasper");
  EXPECT_EQ(r->flashes[0].frame, 12);
  EXPECT_DOUBLE_EQ(r->flashes[0].radiusBreadths, 0.4);
  EXPECT_DOUBLE_EQ(r->flashes[0].offsetBreadths, -0.2);
  EXPECT_DOUBLE_EQ(r->flashes[0].peak, 500.0);
  EXPECT_DOUBLE_EQ(r->flashes[1].radiusBreadths, Flash{}.radiusBreadths);  // defaults
  EXPECT_DOUBLE_EQ(r->flashes[1].peak, Flash{}.peak);
  const auto with = [&](const std::string& from, const std::string& to) {
    return errorOf(std::string(kExample) + replaced(flash, from, to));
  };

  EXPECT_EQ(with("tool = \"grasper\"", "tool = \"scissors\""),
            "move.toml: flash 0: tool: 'scissors' is not a [[tool]] of the script");
  EXPECT_EQ(with("frame = 12", "frame = 180"), "move.toml: flash 0: frame: value 180 out of range [0, 179]");
  EXPECT_EQ(with("frame = 12", "frame = 1.5"), "move.toml: flash 0: frame: expected an integer");
  EXPECT_EQ(with("frame = 12\n", ""), "move.toml: flash 0: frame: missing");
  EXPECT_EQ(with("peak = 500", "peak = -1"), "move.toml: flash 0: peak: value -1 out of range [0, 100000]");
  EXPECT_EQ(with("peak = 500", "glare = 1"), "move.toml: flash 0: glare: unknown key");
}

// The one TOML syntax-error formatter (app/toml_document.hpp) behind both inputs.
TEST(TomlDocument, SyntaxErrorsNameFileAndLineForScriptsAndToolFiles) {
  const std::string broken = "fps = 30\nwidth = = 640\n";
  auto doc = parseTomlDocument(broken, "x.toml");
  ASSERT_FALSE(doc.ok());
  EXPECT_EQ(doc.message().rfind("x.toml:2: ", 0), 0u) << doc.message();
  auto script = parseMotionScript(broken, "x.toml");
  ASSERT_FALSE(script.ok());
  EXPECT_EQ(script.message(), doc.message());
  auto tools = vision::parseToolSpecs(broken, "x.toml");
  ASSERT_FALSE(tools.ok());
  EXPECT_EQ(tools.message(), doc.message());
  EXPECT_TRUE(parseTomlDocument("a = 1\n", "x.toml").ok());
}

TEST(Truth, BreadthOfAShaftAcrossTheViewIsTheTangentAngle) {
  camera::CameraModel cam;
  vision::ToolSpec spec;
  spec.name = "grasper";
  spec.diameterMm = 5.0;
  Keyframe k;
  for (const double z : {30.0, 60.0, 100.0}) {
    k.tip = {0, 0, z};
    k.entry = {-80, 0, z};
    const ToolTruth t = computeTruth(cam, spec, k);
    EXPECT_TRUE(t.visible);
    EXPECT_NEAR(t.pixel.x(), cam.cx, 1e-9);
    EXPECT_NEAR(t.pixel.y(), cam.cy, 1e-9);
    // Tangent lines from the lens to a circle of radius r at distance z: half angle asin(r/z).
    EXPECT_NEAR(t.breadthPx, 2.0 * cam.fx * 2.5 / std::sqrt(z * z - 2.5 * 2.5), 1e-9) << z;
  }
  k.tip = {0, 0, -5};
  EXPECT_FALSE(computeTruth(cam, spec, k).visible);
  cam.fov = camera::FovCircle{319.5, 239.5, 100};
  k.tip = {30, 0, 60};  // 250 px from the centre, outside the circle
  EXPECT_FALSE(computeTruth(cam, spec, k).visible);
}

TEST(Truth, DistortedPixel) {
  camera::CameraModel cam;
  cam.distortion = {-0.28, 0.05, 0, 0, 0};
  vision::ToolSpec spec;
  Keyframe k;
  k.tip = {20, -10, 50};
  const ToolTruth t = computeTruth(cam, spec, k);
  const double x = 0.4, y = -0.2, r2 = x * x + y * y, s = 1 - 0.28 * r2 + 0.05 * r2 * r2;
  EXPECT_NEAR(t.pixel.x(), 500 * x * s + 319.5, 1e-9);
  EXPECT_NEAR(t.pixel.y(), 500 * y * s + 239.5, 1e-9);
}

TEST(SceneMeshes, MarkerColourIsTheHueCentreAndPassesTheToolsTest) {
  vision::ToolSpec blue;
  blue.hueLoDeg = 200;
  blue.hueHiDeg = 250;
  vision::ToolSpec red = blue;
  red.hueLoDeg = 340;
  red.hueHiDeg = 20;  // wraps: centre 0
  for (const auto* s : {&blue, &red}) {
    const glm::vec3 c = markerColour(*s);
    const int r = static_cast<int>(std::lround(255 * c.x)), g = static_cast<int>(std::lround(255 * c.y)),
              b = static_cast<int>(std::lround(255 * c.z));
    EXPECT_TRUE(s->acceptsColour(b, g, r)) << r << " " << g << " " << b;
  }
  const glm::vec3 c = markerColour(blue);  // hue 225: B max, G between, R min
  EXPECT_NEAR(c.z, 1.0f, 1e-6f);
  EXPECT_NEAR(c.x, 0.1f, 1e-6f);
  EXPECT_NEAR(240.0f + 60.0f * (c.x - c.y) / (c.z - c.x), 225.0f, 1e-3f);
  const glm::vec3 w = markerColour(red);
  EXPECT_NEAR(w.x, 1.0f, 1e-6f);
  EXPECT_NEAR(w.y, w.z, 1e-6f);
}

TEST(SceneMeshes, ToolFrameIsOrthonormalAlongTheShaft) {
  const Eigen::Vector3d tip(10, 5, 60), entry(-60, -40, 0);
  const Eigen::Matrix3d r = toolFrame(tip, entry);
  EXPECT_NEAR((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
  EXPECT_NEAR((r.col(2) - (entry - tip).normalized()).norm(), 0, 1e-12);
  EXPECT_NEAR(r.col(0).dot(tip.normalized().cross(r.col(2))), 0,
              1e-12);  // hinge axis in the shaft/view plane
}

}  // namespace
}  // namespace ts::sim
