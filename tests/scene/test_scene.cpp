// Scene-file parser: the issue's example, defaults, and every error message.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <system_error>

#include "app/scene/scene.hpp"

namespace fs = std::filesystem;
using namespace ts::scene;

namespace {

const std::string kCamera = R"("camera": {"fx": 500, "fy": 500, "cx": 319.5, "cy": 239.5})";

// A scene with the standard camera and the given layers (JSON array body).
std::string withLayers(const std::string& layers) {
  return "{" + kCamera + R"(, "layers": [)" + layers + "]}";
}

class SceneParse : public ::testing::Test {
 protected:
  // One folder per process: ctest runs each test as its own process, in
  // parallel, and a shared folder removed by one while another writes into it
  // failed this SetUpTestSuite, which ctest reported as "Skipped".
  static void SetUpTestSuite() {
    g_dir = fs::path(TOOLSIGHT_BINARY_DIR) / ("test_scene_files_" + std::to_string(::getpid()));
    fs::remove_all(g_dir);
    fs::create_directories(g_dir / "sub");
    fs::create_directories(g_dir / "folder.png");
    cv::Mat img(4, 6, CV_8UC3, cv::Scalar(10, 20, 30));
    ASSERT_TRUE(cv::imwrite((g_dir / "tissue.png").string(), img));
    std::ofstream(g_dir / "notes.txt") << "not an image\n";
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(g_dir, ec);
  }

  static Scene parsed(const std::string& text) {
    auto r = parseScene(text, "scene.json", g_dir);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.message());
    return r.ok() ? r.value() : Scene{};
  }

  // The error message; every one must be a single line.
  static std::string errorOf(const std::string& text) {
    auto r = parseScene(text, "scene.json", g_dir);
    if (r.ok()) return "<parsed without error>";
    EXPECT_EQ(r.message().find('\n'), std::string::npos) << r.message();
    return r.message();
  }

  static inline fs::path g_dir;
};

TEST_F(SceneParse, IssueExampleParsesToItsValues) {
  // The example from issue 2 section 4, comment included, with a real image.
  const std::string text = R"({ "width": 640, "height": 480,
  "camera": { "fx": 500, "fy": 500, "cx": 319.5, "cy": 239.5 },
  "background": { "image": "tissue.png" },          // or { "color": [r, g, b] }, 0-255
  "layers": [
    { "type": "mesh", "shape": "box", "size": [30, 30, 30],           // sphere: "radius"; cylinder: "radius", "length"
      "pose": { "translation": [0, 0, 100], "rotation_deg": [0, 30, 0] }, "color": [80, 160, 255, 128] },
    { "type": "lines",   "space": "camera", "points": [[-10, 0, 80], [10, 0, 80]], "closed": false, "width": 2, "color": [0, 255, 0, 255] },
    { "type": "polygon", "space": "pixel",  "points": [[10, 10], [60, 10], [35, 50]], "color": [255, 0, 0, 96] },
    { "type": "marker",  "space": "camera", "at": [10, -5, 80], "shape": "+", "size": 12, "width": 2, "color": [255, 255, 0, 255] },
    { "type": "text",    "at": [20, 460], "text": "Here 2", "size": 18, "color": [255, 255, 255, 255] }
  ] })";
  const Scene s = parsed(text);
  EXPECT_EQ(s.width, 640);
  EXPECT_EQ(s.height, 480);
  EXPECT_EQ(s.camera.fx, 500.0);
  EXPECT_EQ(s.camera.fy, 500.0);
  EXPECT_EQ(s.camera.cx, 319.5);
  EXPECT_EQ(s.camera.cy, 239.5);
  ASSERT_TRUE(s.background.image.has_value());
  EXPECT_EQ(*s.background.image, (g_dir / "tissue.png").lexically_normal());
  EXPECT_FALSE(s.background.undistort);
  ASSERT_EQ(s.layers.size(), 5u);

  const auto& mesh = std::get<MeshLayer>(s.layers[0]);
  EXPECT_EQ(mesh.shape, MeshLayer::Shape::Box);
  EXPECT_EQ(mesh.size, glm::dvec3(30, 30, 30));
  EXPECT_EQ(mesh.pose.translation, glm::dvec3(0, 0, 100));
  EXPECT_EQ(mesh.pose.rotationDeg, glm::dvec3(0, 30, 0));
  EXPECT_EQ(mesh.color, (Rgba{80, 160, 255, 128}));

  const auto& lines = std::get<LinesLayer>(s.layers[1]);
  EXPECT_EQ(lines.space, Space::Camera);
  ASSERT_EQ(lines.points.size(), 2u);
  EXPECT_EQ(lines.points[0], glm::dvec3(-10, 0, 80));
  EXPECT_EQ(lines.points[1], glm::dvec3(10, 0, 80));
  EXPECT_FALSE(lines.closed);
  EXPECT_EQ(lines.width, 2.0);
  EXPECT_EQ(lines.color, (Rgba{0, 255, 0, 255}));
  EXPECT_FALSE(lines.depthTest);

  const auto& poly = std::get<PolygonLayer>(s.layers[2]);
  EXPECT_EQ(poly.space, Space::Pixel);
  ASSERT_EQ(poly.points.size(), 3u);
  EXPECT_EQ(poly.points[0], glm::dvec3(10, 10, 0));
  EXPECT_EQ(poly.points[1], glm::dvec3(60, 10, 0));
  EXPECT_EQ(poly.points[2], glm::dvec3(35, 50, 0));
  EXPECT_EQ(poly.color, (Rgba{255, 0, 0, 96}));

  const auto& marker = std::get<MarkerLayer>(s.layers[3]);
  EXPECT_EQ(marker.space, Space::Camera);
  EXPECT_EQ(marker.at, glm::dvec3(10, -5, 80));
  EXPECT_EQ(marker.shape, MarkerLayer::Shape::Plus);
  EXPECT_EQ(marker.size, 12.0);
  EXPECT_EQ(marker.width, 2.0);
  EXPECT_EQ(marker.color, (Rgba{255, 255, 0, 255}));

  const auto& label = std::get<TextLayer>(s.layers[4]);
  EXPECT_EQ(label.at, glm::dvec2(20, 460));
  EXPECT_EQ(label.text, "Here 2");
  EXPECT_EQ(label.size, 18.0);
  EXPECT_EQ(label.color, (Rgba{255, 255, 255, 255}));
}

TEST_F(SceneParse, DefaultsForOptionalKeys) {
  const Scene s = parsed(withLayers(R"(
    {"type": "lines", "points": [[0, 0], [5, 5]]},
    {"type": "polygon", "points": [[0, 0], [5, 0], [5, 5]]},
    {"type": "marker", "at": [3, 4]},
    {"type": "arc", "center": [100, 100], "radius": 20},
    {"type": "text", "at": [1, 2], "text": "a"},
    {"type": "mesh", "shape": "sphere", "radius": 7})"));
  EXPECT_EQ(s.width, 640);
  EXPECT_EQ(s.height, 480);
  EXPECT_EQ(s.camera.nearMm, 1.0);
  EXPECT_EQ(s.camera.farMm, 2000.0);
  EXPECT_TRUE(s.camera.distortion.empty());
  EXPECT_FALSE(s.background.image.has_value());
  EXPECT_EQ(s.background.color, (Rgba{0, 0, 0, 255}));
  EXPECT_FALSE(s.background.undistort);
  ASSERT_EQ(s.layers.size(), 6u);
  const Rgba white{255, 255, 255, 255};

  const auto& lines = std::get<LinesLayer>(s.layers[0]);
  EXPECT_EQ(lines.space, Space::Pixel);
  EXPECT_FALSE(lines.closed);
  EXPECT_EQ(lines.width, 1.0);
  EXPECT_EQ(lines.color, white);
  EXPECT_FALSE(lines.depthTest);

  const auto& poly = std::get<PolygonLayer>(s.layers[1]);
  EXPECT_EQ(poly.space, Space::Pixel);
  EXPECT_EQ(poly.color, white);
  EXPECT_FALSE(poly.depthTest);

  const auto& marker = std::get<MarkerLayer>(s.layers[2]);
  EXPECT_EQ(marker.at, glm::dvec3(3, 4, 0));
  EXPECT_EQ(marker.shape, MarkerLayer::Shape::Plus);
  EXPECT_EQ(marker.size, 10.0);
  EXPECT_EQ(marker.width, 1.0);
  EXPECT_EQ(marker.color, white);

  const auto& arc = std::get<ArcLayer>(s.layers[3]);
  EXPECT_EQ(arc.startDeg, 0.0);
  EXPECT_EQ(arc.endDeg, 360.0);
  EXPECT_EQ(arc.width, 1.0);
  EXPECT_EQ(arc.color, white);

  const auto& label = std::get<TextLayer>(s.layers[4]);
  EXPECT_EQ(label.size, 16.0);
  EXPECT_EQ(label.color, white);

  const auto& mesh = std::get<MeshLayer>(s.layers[5]);
  EXPECT_EQ(mesh.shape, MeshLayer::Shape::Sphere);
  EXPECT_EQ(mesh.radius, 7.0);
  EXPECT_EQ(mesh.pose.translation, glm::dvec3(0.0));
  EXPECT_EQ(mesh.pose.rotationDeg, glm::dvec3(0.0));
  EXPECT_EQ(mesh.color, white);
}

TEST_F(SceneParse, EveryLayerKindAndOption) {
  const std::string text = R"({"width": 320, "height": 240, "comment": "top",
    "camera": {"fx": 400, "fy": 410, "cx": 159.5, "cy": 119.5, "near": 5, "far": 500,
               "distortion": [-0.1, 0.01, 0.001, -0.002, 0.0005], "comment": "cam"},
    "background": {"image": "sub/../tissue.png", "undistort": true},
    "layers": [
      {"type": "mesh", "shape": "cylinder", "radius": 2.5, "length": 40, "color": [1, 2, 3],
       "pose": {"translation": [1, 2, 3], "comment": "p"}},
      {"type": "lines", "space": "camera", "points": [[0, 0, -5], [0, 0, 0], [1, 1, 50]], "closed": true,
       "depth_test": true, "comment": "z <= 0 is the renderer's to clip"},
      {"type": "polygon", "space": "camera", "points": [[0, 0, 50], [10, 0, 50], [10, 10, 50], [0, 10, 50]],
       "depth_test": true},
      {"type": "marker", "at": [1.5, 2.5], "shape": "x"},
      {"type": "marker", "at": [1, 2], "shape": "circle", "size": 8.5, "width": 0.5},
      {"type": "arc", "center": [160, 120], "radius": 50, "start_deg": -90, "end_deg": 180, "width": 3},
      {"type": "sector", "center": [160, 120], "inner_radius": 0, "outer_radius": 60,
       "start_deg": 350, "end_deg": 710, "color": [9, 8, 7, 6]},
      {"type": "text", "at": [5, 230], "text": "Leber 12 mm \u2013 \u00b10.5 \u00fc", "size": 14}
    ]})";
  const Scene s = parsed(text);
  EXPECT_EQ(s.width, 320);
  EXPECT_EQ(s.height, 240);
  EXPECT_EQ(s.camera.fy, 410.0);
  EXPECT_EQ(s.camera.nearMm, 5.0);
  EXPECT_EQ(s.camera.farMm, 500.0);
  EXPECT_EQ(s.camera.distortion, (std::vector<double>{-0.1, 0.01, 0.001, -0.002, 0.0005}));
  EXPECT_EQ(*s.background.image, (g_dir / "tissue.png").lexically_normal());
  EXPECT_TRUE(s.background.undistort);
  ASSERT_EQ(s.layers.size(), 8u);

  const auto& cyl = std::get<MeshLayer>(s.layers[0]);
  EXPECT_EQ(cyl.shape, MeshLayer::Shape::Cylinder);
  EXPECT_EQ(cyl.radius, 2.5);
  EXPECT_EQ(cyl.length, 40.0);
  EXPECT_EQ(cyl.color, (Rgba{1, 2, 3, 255}));
  EXPECT_EQ(cyl.pose.translation, glm::dvec3(1, 2, 3));

  const auto& lines = std::get<LinesLayer>(s.layers[1]);
  EXPECT_TRUE(lines.closed);
  EXPECT_TRUE(lines.depthTest);
  ASSERT_EQ(lines.points.size(), 3u);
  EXPECT_EQ(lines.points[0], glm::dvec3(0, 0, -5));

  const auto& poly = std::get<PolygonLayer>(s.layers[2]);
  EXPECT_EQ(poly.space, Space::Camera);
  EXPECT_EQ(poly.points.size(), 4u);
  EXPECT_TRUE(poly.depthTest);

  EXPECT_EQ(std::get<MarkerLayer>(s.layers[3]).shape, MarkerLayer::Shape::Cross);
  EXPECT_EQ(std::get<MarkerLayer>(s.layers[3]).at, glm::dvec3(1.5, 2.5, 0));
  const auto& circle = std::get<MarkerLayer>(s.layers[4]);
  EXPECT_EQ(circle.shape, MarkerLayer::Shape::Circle);
  EXPECT_EQ(circle.size, 8.5);
  EXPECT_EQ(circle.width, 0.5);

  const auto& arc = std::get<ArcLayer>(s.layers[5]);
  EXPECT_EQ(arc.center, glm::dvec2(160, 120));
  EXPECT_EQ(arc.radius, 50.0);
  EXPECT_EQ(arc.startDeg, -90.0);
  EXPECT_EQ(arc.endDeg, 180.0);
  EXPECT_EQ(arc.width, 3.0);

  const auto& sector = std::get<SectorLayer>(s.layers[6]);
  EXPECT_EQ(sector.innerRadius, 0.0);
  EXPECT_EQ(sector.outerRadius, 60.0);
  EXPECT_EQ(sector.startDeg, 350.0);
  EXPECT_EQ(sector.endDeg, 710.0);
  EXPECT_EQ(sector.color, (Rgba{9, 8, 7, 6}));

  const auto& label = std::get<TextLayer>(s.layers[7]);
  EXPECT_EQ(label.text,
            "Leber 12 mm \xE2\x80\x93 \xC2\xB1"
            "0.5 \xC3\xBC");
  EXPECT_EQ(label.size, 14.0);
}

TEST_F(SceneParse, ColorBackgroundAndRawUtf8Text) {
  const Scene s = parsed("{" + kCamera + R"(, "background": {"color": [12, 34, 56]},
    "layers": [{"type": "text", "at": [0, 10], "text": "Leber 12 mm – ±0.5"}]})");
  EXPECT_EQ(s.background.color, (Rgba{12, 34, 56, 255}));
  EXPECT_FALSE(s.background.image.has_value());
  EXPECT_EQ(std::get<TextLayer>(s.layers[0]).text,
            "Leber 12 mm \xE2\x80\x93 \xC2\xB1"
            "0.5");
}

TEST_F(SceneParse, InvalidJsonNamesLineAndColumn) {
  EXPECT_EQ(errorOf("{\n  \"width\": 640,\n  \"height\" 480\n}"),
            "scene.json: invalid JSON at line 3, column 14: syntax error while parsing object separator - "
            "unexpected number literal; expected ':'");
  // Columns count bytes; a line break read past a token counts as its line.
  EXPECT_EQ(errorOf("{\n\t\"camera\": {\n\t\t\"fx\": 500,,\n}"),
            "scene.json: invalid JSON at line 3, column 13: syntax error while parsing object key - "
            "unexpected ','; expected string literal");
  EXPECT_EQ(errorOf(""),
            "scene.json: invalid JSON at line 1, column 1: syntax error while parsing value - "
            "unexpected end of input; expected '[', '{', or a literal");
  EXPECT_EQ(errorOf("{\"width\": 640,}"),
            "scene.json: invalid JSON at line 1, column 15: syntax error while parsing object key - "
            "unexpected '}'; expected string literal");
  EXPECT_EQ(errorOf("{\"width\": 1e999}"), "scene.json: invalid JSON: number overflow parsing '1e999'");
}

TEST_F(SceneParse, InvalidUtf8IsRejected) {
  // The JSON reader rejects ill-formed UTF-8 and names the offending byte.
  auto column = [](const std::string& text, const std::string& bad, std::size_t after = 0) {
    return std::to_string(text.find(bad) + after + 1);
  };
  const std::string lone = withLayers("{\"type\": \"text\", \"at\": [0, 0], \"text\": \"Leber \xFF\"}");
  EXPECT_EQ(errorOf(lone), "scene.json: invalid JSON at line 1, column " + column(lone, "\xFF") +
                               ": syntax error while parsing value - invalid string: ill-formed UTF-8 byte");
  const std::string truncated = withLayers("{\"type\": \"text\", \"at\": [0, 0], \"text\": \"\xC3\x28\"}");
  EXPECT_EQ(errorOf(truncated),
            "scene.json: invalid JSON at line 1, column " + column(truncated, "\x28") +
                ": syntax error while parsing value - invalid string: ill-formed UTF-8 byte");
  // An unpaired surrogate is found at the byte after it (here the closing quote).
  const std::string surrogate = withLayers(R"({"type": "text", "at": [0, 0], "text": "\ud800"})");
  EXPECT_EQ(errorOf(surrogate),
            "scene.json: invalid JSON at line 1, column " + column(surrogate, "800\"}", 3) +
                ": "
                "syntax error while parsing value - invalid string: surrogate U+D800..U+DBFF must be "
                "followed by U+DC00..U+DFFF");
}

TEST_F(SceneParse, TopLevelShape) {
  EXPECT_EQ(errorOf("[1, 2]"), "scene.json: expected a JSON object at the top level");
  EXPECT_EQ(errorOf(R"({"layers": []})"), "scene.json: /camera: required key is missing");
  EXPECT_EQ(errorOf("{" + kCamera + "}"), "scene.json: /layers: required key is missing");
  EXPECT_EQ(errorOf("{" + kCamera + R"(, "layers": {}})"),
            "scene.json: /layers: expected an array, got an object");
  EXPECT_EQ(errorOf(withLayers("3")), "scene.json: /layers/0: expected an object, got a number");
  EXPECT_EQ(errorOf("{" + kCamera + R"(, "layers": [], "widht": 3})"),
            "scene.json: /widht: unknown key \"widht\" (expected width, height, camera, background, layers)");
  EXPECT_EQ(
      errorOf("{" + kCamera + R"(, "layers": [], "a/b~c": 3})"),
      "scene.json: /a~1b~0c: unknown key \"a/b~c\" (expected width, height, camera, background, layers)");
  EXPECT_EQ(
      errorOf("{" + kCamera + R"(, "layers": [], "a\nb": 3})"),
      "scene.json: /a\\u000ab: unknown key \"a\\nb\" (expected width, height, camera, background, layers)");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "me\"sh"})")),
            "scene.json: /layers/0/type: unknown layer type \"me\\\"sh\" (expected mesh, lines, polygon, "
            "marker, arc, "
            "sector, text, volume)");
  EXPECT_EQ(errorOf("{" + kCamera + R"(, "layers": [], "width": 640, "width": 320})"),
            "scene.json: /width: duplicate key");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "lines", "points": [[0, 0], [1, 1]]},
                                  {"type": "marker", "at": [1, 1], "size": 3, "size": 4})")),
            "scene.json: /layers/1/size: duplicate key");
}

TEST_F(SceneParse, ImageSize) {
  auto sized = [](const std::string& wh) { return "{" + wh + ", " + kCamera + R"(, "layers": []})"; };
  EXPECT_EQ(parsed(sized(R"("width": 1, "height": 8192)")).height, 8192);
  EXPECT_EQ(errorOf(sized(R"("width": 0)")), "scene.json: /width: expected an integer 1-8192, got 0");
  EXPECT_EQ(errorOf(sized(R"("height": 8193)")), "scene.json: /height: expected an integer 1-8192, got 8193");
  EXPECT_EQ(errorOf(sized(R"("width": 640.5)")), "scene.json: /width: expected an integer 1-8192, got 640.5");
  EXPECT_EQ(errorOf(sized(R"("width": "640")")),
            "scene.json: /width: expected an integer 1-8192, got a string");
}

TEST_F(SceneParse, CameraErrors) {
  auto cam = [](const std::string& body) { return R"({"camera": {)" + body + R"(}, "layers": []})"; };
  const std::string base = R"("fx": 500, "fy": 500, "cx": 319.5, "cy": 239.5)";
  EXPECT_EQ(errorOf(cam(R"("fy": 500, "cx": 319.5, "cy": 239.5)")),
            "scene.json: /camera/fx: required key is missing");
  EXPECT_EQ(errorOf(cam(R"("fx": 0, "fy": 500, "cx": 319.5, "cy": 239.5)")),
            "scene.json: /camera/fx: expected a number > 0, got 0");
  EXPECT_EQ(errorOf(cam(R"("fx": 500, "fy": -2.5, "cx": 319.5, "cy": 239.5)")),
            "scene.json: /camera/fy: expected a number > 0, got -2.5");
  EXPECT_EQ(errorOf(cam(R"("fx": 500, "fy": 500, "cx": null, "cy": 239.5)")),
            "scene.json: /camera/cx: expected a number, got null");
  EXPECT_EQ(errorOf(cam(base + R"(, "f": 3)")),
            "scene.json: /camera/f: unknown key \"f\" (expected fx, fy, cx, cy, distortion, near, far)");
  EXPECT_EQ(errorOf(cam(base + R"(, "distortion": [0.1, 0.2, 0.3])")),
            "scene.json: /camera/distortion: expected 4, 5, 8, 12 or 14 numbers (OpenCV k1 k2 p1 p2 [k3 "
            "...]), got 3");
  EXPECT_EQ(errorOf(cam(base + R"(, "distortion": [0.1, 0.2, "x", 0.3])")),
            "scene.json: /camera/distortion/2: expected a number, got a string");
  EXPECT_EQ(errorOf(cam(base + R"(, "near": 0)")), "scene.json: /camera/near: expected a number > 0, got 0");
  EXPECT_EQ(errorOf(cam(base + R"(, "near": 10, "far": 10)")),
            "scene.json: /camera/far: must be greater than near (10), got 10");
  EXPECT_EQ(errorOf(cam(base + R"(, "near": 3000)")),
            "scene.json: /camera/near: must be less than far (2000), got 3000");
  for (int k : {4, 8, 12, 14}) {
    std::string coeffs = "0";
    for (int i = 1; i < k; ++i) coeffs += ", 0";
    EXPECT_EQ(parsed(cam(base + R"(, "distortion": [)" + coeffs + "]")).camera.distortion.size(),
              static_cast<std::size_t>(k));
  }
}

TEST_F(SceneParse, BackgroundErrors) {
  auto bg = [](const std::string& body) {
    return "{" + kCamera + R"(, "background": {)" + body + R"(}, "layers": []})";
  };
  EXPECT_EQ(errorOf(bg(R"("image": "missing.png")")),
            "scene.json: /background/image: cannot read \"missing.png\"");
  EXPECT_EQ(errorOf(bg(R"("image": "folder.png")")),
            "scene.json: /background/image: cannot read \"folder.png\"");
  EXPECT_EQ(errorOf(bg(R"("image": "notes.txt")")),
            "scene.json: /background/image: \"notes.txt\" is not an image format OpenCV can read");
  EXPECT_EQ(errorOf(bg(R"("image": "")")), "scene.json: /background/image: expected a non-empty string");
  EXPECT_EQ(errorOf(bg(R"("image": "tissue.png", "color": [0, 0, 0])")),
            "scene.json: /background/color: give either \"image\" or \"color\", not both");
  EXPECT_EQ(errorOf(bg("")), "scene.json: /background: expected \"image\" or \"color\"");
  EXPECT_EQ(errorOf(bg(R"("color": [0, 0, 0, 255])")),
            "scene.json: /background/color: expected [r, g, b] (integers 0-255), got 4 numbers");
  EXPECT_EQ(errorOf(bg(R"("color": [0, 256, 0])")),
            "scene.json: /background/color/1: expected an integer 0-255, got 256");
  EXPECT_EQ(errorOf(bg(R"("image": "tissue.png", "undistort": true)")),
            "scene.json: /background/undistort: undistort needs /camera/distortion");
  EXPECT_EQ(errorOf(bg(R"("color": [1, 2, 3], "undistort": true)")),
            "scene.json: /background/undistort: undistort applies to an image background only");
  EXPECT_EQ(errorOf(bg(R"("image": "tissue.png", "undistort": 1)")),
            "scene.json: /background/undistort: expected true or false, got a number");
  EXPECT_EQ(errorOf(bg(R"("colour": [1, 2, 3])")),
            "scene.json: /background/colour: unknown key \"colour\" (expected image, color, undistort)");
}

TEST_F(SceneParse, LayerTypeErrors) {
  EXPECT_EQ(
      errorOf(withLayers(R"({"type": "meshh", "shape": "box"})")),
      "scene.json: /layers/0/type: unknown layer type \"meshh\" (expected mesh, lines, polygon, marker, arc, "
      "sector, text, volume)");
  EXPECT_EQ(errorOf(withLayers(R"({"shape": "box"})")),
            "scene.json: /layers/0/type: required key is missing");
  EXPECT_EQ(errorOf(withLayers(R"({"type": 1})")),
            "scene.json: /layers/0/type: expected a string, got a number");
}

TEST_F(SceneParse, PointErrors) {
  // The issue's example message: the second point of a camera-space polyline has two numbers.
  EXPECT_EQ(errorOf(withLayers(R"({"type": "text", "at": [0, 0], "text": "a"},
                                  {"type": "text", "at": [0, 0], "text": "b"},
                                  {"type": "lines", "space": "camera", "points": [[0, 0, 10], [1, 1]]})")),
            "scene.json: /layers/2/points/1: expected 3 numbers (camera space), got 2");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "lines", "points": [[0, 0], [1, 1, 1]]})")),
            "scene.json: /layers/0/points/1: expected 2 numbers (pixel space), got 3");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "lines", "points": [[0, 0], 5]})")),
            "scene.json: /layers/0/points/1: expected an array of 2 numbers (pixel space)");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "lines", "points": [[0, 0], [1, true]]})")),
            "scene.json: /layers/0/points/1/1: expected a number, got a boolean");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "lines", "points": [[0, 0]]})")),
            "scene.json: /layers/0/points: expected at least 2 points, got 1");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "polygon", "points": [[0, 0], [1, 1]]})")),
            "scene.json: /layers/0/points: expected at least 3 points, got 2");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "polygon"})")),
            "scene.json: /layers/0/points: required key is missing");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "marker", "space": "camera", "at": [1, 2]})")),
            "scene.json: /layers/0/at: expected 3 numbers (camera space), got 2");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "marker", "space": "world", "at": [1, 2]})")),
            "scene.json: /layers/0/space: unknown space \"world\" (expected pixel or camera)");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "lines", "points": [[0, 0], [1, 1]], "depth_test": true})")),
            "scene.json: /layers/0/depth_test: depth_test applies to camera-space layers only");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "lines", "points": [[0, 0], [1, 1]], "closed": "yes"})")),
            "scene.json: /layers/0/closed: expected true or false, got a string");
}

TEST_F(SceneParse, MeshErrors) {
  EXPECT_EQ(errorOf(withLayers(R"({"type": "mesh", "shape": "cube", "size": [1, 1, 1]})")),
            "scene.json: /layers/0/shape: unknown shape \"cube\" (expected box, sphere, cylinder)");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "mesh", "shape": "box", "size": [1, 1]})")),
            "scene.json: /layers/0/size: expected 3 numbers, got 2");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "mesh", "shape": "box", "size": [1, 0, 1]})")),
            "scene.json: /layers/0/size/1: expected a number > 0, got 0");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "mesh", "shape": "box", "size": [1, 1, 1], "radius": 3})")),
            "scene.json: /layers/0/radius: not used by shape \"box\"");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "mesh", "shape": "sphere", "radius": 3, "length": 3})")),
            "scene.json: /layers/0/length: not used by shape \"sphere\"");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "mesh", "shape": "cylinder", "radius": 3})")),
            "scene.json: /layers/0/length: required key is missing");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "mesh", "shape": "sphere", "radius": -1})")),
            "scene.json: /layers/0/radius: expected a number > 0, got -1");
  EXPECT_EQ(
      errorOf(
          withLayers(R"({"type": "mesh", "shape": "sphere", "radius": 1, "pose": {"rotation": [0, 0, 0]}})")),
      "scene.json: /layers/0/pose/rotation: unknown key \"rotation\" (expected translation, rotation_deg)");
  EXPECT_EQ(errorOf(withLayers(
                R"({"type": "mesh", "shape": "sphere", "radius": 1, "pose": {"translation": [0, 0]}})")),
            "scene.json: /layers/0/pose/translation: expected 3 numbers, got 2");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "mesh", "shape": "sphere", "radius": 1, "colour": [1, 1, 1]})")),
            "scene.json: /layers/0/colour: unknown key \"colour\" (expected type, shape, size, radius, "
            "length, pose, "
            "color)");
}

TEST_F(SceneParse, ColorErrors) {
  EXPECT_EQ(
      errorOf(withLayers(R"({"type": "marker", "at": [0, 0], "color": [1, 2]})")),
      "scene.json: /layers/0/color: expected [r, g, b] or [r, g, b, a] (integers 0-255), got 2 numbers");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "marker", "at": [0, 0], "color": [1, 2, 3, 300]})")),
            "scene.json: /layers/0/color/3: expected an integer 0-255, got 300");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "marker", "at": [0, 0], "color": [1, 2, 3, 0.5]})")),
            "scene.json: /layers/0/color/3: expected an integer 0-255, got 0.5");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "marker", "at": [0, 0], "color": "red"})")),
            "scene.json: /layers/0/color: expected an array, got a string");
}

TEST_F(SceneParse, StrokeAndMarkerErrors) {
  EXPECT_EQ(errorOf(withLayers(R"({"type": "lines", "points": [[0, 0], [1, 1]], "width": 0})")),
            "scene.json: /layers/0/width: expected a number > 0, got 0");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "marker", "at": [0, 0], "shape": "o"})")),
            "scene.json: /layers/0/shape: unknown marker shape \"o\" (expected +, x, circle)");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "marker", "at": [0, 0], "size": -4})")),
            "scene.json: /layers/0/size: expected a number > 0, got -4");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "marker", "at": [0, 0], "closed": true})")),
            "scene.json: /layers/0/closed: unknown key \"closed\" (expected type, space, at, shape, size, "
            "width, color, "
            "depth_test)");
}

TEST_F(SceneParse, ArcAndSectorErrors) {
  EXPECT_EQ(errorOf(withLayers(R"({"type": "arc", "center": [0, 0], "radius": 0})")),
            "scene.json: /layers/0/radius: expected a number > 0, got 0");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "arc", "center": [0], "radius": 1})")),
            "scene.json: /layers/0/center: expected 2 numbers, got 1");
  EXPECT_EQ(errorOf(withLayers(
                R"({"type": "arc", "center": [0, 0], "radius": 1, "start_deg": 90, "end_deg": 90})")),
            "scene.json: /layers/0/end_deg: end_deg (90) must be greater than start_deg (90)");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "arc", "center": [0, 0], "radius": 1, "start_deg": 400})")),
            "scene.json: /layers/0/start_deg: end_deg (360) must be greater than start_deg (400)");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "arc", "center": [0, 0], "radius": 1, "start_deg": -10})")),
            "scene.json: /layers/0/start_deg: end_deg - start_deg is 370 degrees, at most 360 allowed");
  const std::string sector = R"({"type": "sector", "center": [0, 0], )";
  EXPECT_EQ(errorOf(withLayers(sector +
                               R"("inner_radius": 20, "outer_radius": 20, "start_deg": 0, "end_deg": 45})")),
            "scene.json: /layers/0/outer_radius: outer_radius (20) must be greater than inner_radius (20)");
  EXPECT_EQ(errorOf(withLayers(sector +
                               R"("inner_radius": -1, "outer_radius": 20, "start_deg": 0, "end_deg": 45})")),
            "scene.json: /layers/0/inner_radius: expected a number >= 0, got -1");
  EXPECT_EQ(errorOf(withLayers(sector + R"("inner_radius": 5, "outer_radius": 20, "start_deg": 0})")),
            "scene.json: /layers/0/end_deg: required key is missing");
  EXPECT_EQ(errorOf(withLayers(sector +
                               R"("inner_radius": 5, "outer_radius": 20, "start_deg": 0, "end_deg": -45})")),
            "scene.json: /layers/0/end_deg: end_deg (-45) must be greater than start_deg (0)");
  EXPECT_EQ(
      errorOf(withLayers(sector + R"("inner_radius": 5, "outer_radius": 20, "start_deg": 0, "end_deg": 45,
                                          "width": 2})")),
      "scene.json: /layers/0/width: unknown key \"width\" (expected type, center, inner_radius, "
      "outer_radius, "
      "start_deg, end_deg, color)");
}

TEST_F(SceneParse, TextErrors) {
  EXPECT_EQ(errorOf(withLayers(R"({"type": "text", "at": [0, 0], "text": ""})")),
            "scene.json: /layers/0/text: expected a non-empty string");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "text", "at": [0, 0], "text": 12})")),
            "scene.json: /layers/0/text: expected a string, got a number");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "text", "at": [0, 0, 1], "text": "a"})")),
            "scene.json: /layers/0/at: expected 2 numbers, got 3");
  EXPECT_EQ(errorOf(withLayers(R"({"type": "text", "at": [0, 0], "text": "a", "size": 0})")),
            "scene.json: /layers/0/size: expected a number > 0, got 0");
}

TEST_F(SceneParse, LoadSceneResolvesImagesAgainstTheFilesFolder) {
  const fs::path file = g_dir / "sub" / "scene.json";
  std::ofstream(file) << "{" << kCamera << R"(, "background": {"image": "../tissue.png"}, "layers": []})";
  auto r = loadScene(file);
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(*r->background.image, (g_dir / "tissue.png").lexically_normal());
  EXPECT_TRUE(fs::exists(*r->background.image));

  const fs::path bad = g_dir / "sub" / "bad.json";
  std::ofstream(bad) << "{" << kCamera << R"(, "background": {"image": "tissue.png"}, "layers": []})";
  auto e = loadScene(bad);
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.message(), bad.string() + ": /background/image: cannot read \"tissue.png\"");
}

TEST_F(SceneParse, AbsoluteImagePathIsKept) {
  const fs::path image = fs::absolute(g_dir / "tissue.png").lexically_normal();
  const nlohmann::json path = image.string();
  const Scene s =
      parsed("{" + kCamera + R"(, "background": {"image": )" + path.dump() + R"(}, "layers": []})");
  EXPECT_EQ(*s.background.image, image);
}

TEST_F(SceneParse, LoadSceneMissingFile) {
  const fs::path file = g_dir / "nope.json";
  auto r = loadScene(file);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.message(), file.string() + ": cannot read scene file");
  auto d = loadScene(g_dir);
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.message(), g_dir.string() + ": is a directory, expected a scene file");
}

// The committed scenes: every golden scene parses, every bad one fails with
// the message listed beside it (the CLI error tests rely on both).
TEST(SceneFiles, GoldenScenesParse) {
  const fs::path folder = fs::path(TOOLSIGHT_SOURCE_DIR) / "tests" / "scenes";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() != ".json") continue;
    ++count;
    auto r = loadScene(entry.path());
    ASSERT_TRUE(r.ok()) << r.message();
    EXPECT_LE(r->width, 640) << entry.path();
    EXPECT_LE(r->height, 480) << entry.path();
    EXPECT_FALSE(r->layers.empty() && !r->background.image) << entry.path() << ": draws nothing";
  }
  EXPECT_GE(count, 10);
}

TEST(SceneFiles, BadScenesGiveTheirListedMessage) {
  const fs::path folder = fs::path(TOOLSIGHT_SOURCE_DIR) / "tests" / "scenes" / "bad";
  std::map<std::string, std::string> expected;
  std::ifstream list(folder / "expected_errors.txt");
  ASSERT_TRUE(list.good());
  for (std::string line; std::getline(list, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    ASSERT_NE(tab, std::string::npos) << line;
    expected[line.substr(0, tab)] = line.substr(tab + 1);
  }
  int count = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() != ".json") continue;
    ++count;
    const std::string name = entry.path().filename().string();
    ASSERT_TRUE(expected.count(name)) << name << " is not listed in expected_errors.txt";
    auto r = loadScene(entry.path());
    ASSERT_FALSE(r.ok()) << name;
    EXPECT_EQ(r.message(), entry.path().string() + ": " + expected[name]);
  }
  EXPECT_EQ(count, static_cast<int>(expected.size()));
}

}  // namespace
