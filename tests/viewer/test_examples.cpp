// Issue 14 §4: the files in examples/ that the docs and the --help examples
// point at load through the same readers the commands use, and say what their
// comments say, so they never go stale. (examples/demo/toolsight.toml is
// checked in test_viewer_config.)
#include <gtest/gtest.h>

#include <filesystem>
#include <variant>

#include "app/camera/camera_file.hpp"
#include "app/scene/scene.hpp"
#include "app/sim/motion_script.hpp"
#include "app/vision/tool_spec.hpp"

namespace {

namespace fs = std::filesystem;
const fs::path kExamples = fs::path(TOOLSIGHT_SOURCE_DIR) / "examples";

TEST(Examples, TheCalibrationIsAScopeAt640x480WithItsFieldOfView) {
  auto cam = ts::camera::loadCameraModel(kExamples / "calibration.yml");
  ASSERT_TRUE(cam.ok()) << cam.message();
  EXPECT_EQ(cam->width, 640);
  EXPECT_EQ(cam->height, 480);
  EXPECT_EQ(cam->distortion.size(), 5u);
  ASSERT_TRUE(cam->fov.has_value());
  EXPECT_LT(cam->fov->radius, 240.0);  // the circle lies inside the frame
}

TEST(Examples, TheSceneHasACubeAShaftAMarkerAndALabel) {
  auto s = ts::scene::loadScene(kExamples / "scene.json");
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(s->width, 640);
  ASSERT_EQ(s->layers.size(), 4u);
  EXPECT_TRUE(std::holds_alternative<ts::scene::MeshLayer>(s->layers[0]));
  EXPECT_TRUE(std::holds_alternative<ts::scene::LinesLayer>(s->layers[1]));
  EXPECT_TRUE(std::holds_alternative<ts::scene::MarkerLayer>(s->layers[2]));
  EXPECT_TRUE(std::holds_alternative<ts::scene::TextLayer>(s->layers[3]));
}

TEST(Examples, TheDemoToolsAndMotionScriptLoad) {
  auto tools = ts::vision::loadToolSpecs(kExamples / "demo/tools.toml");
  ASSERT_TRUE(tools.ok()) << tools.message();
  ASSERT_EQ(tools->size(), 2u);
  EXPECT_EQ((*tools)[0].role, ts::vision::ToolRole::Grasper);
  EXPECT_EQ((*tools)[1].role, ts::vision::ToolRole::Scissors);
  auto script = ts::sim::loadMotionScript(kExamples / "demo/session.toml");
  ASSERT_TRUE(script.ok()) << script.message();
  EXPECT_DOUBLE_EQ(script->durationS, 24.5);
  EXPECT_DOUBLE_EQ(script->fps, 30.0);
  EXPECT_EQ(script->tools.size(), 2u);
}

}  // namespace
