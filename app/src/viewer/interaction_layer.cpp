#include "app/viewer/interaction_layer.hpp"

#include <algorithm>

namespace ts::viewer {
namespace {

// Drawing constants of the menus and the cube (px, 0..1).
constexpr float kCubeEdgePx = 2.0f;
constexpr double kHighlightAlphaGain = 1.8;
const glm::vec4 kLabelColour{1.0f, 1.0f, 1.0f, 0.95f};
const glm::vec4 kProgressColour{1.0f, 0.9f, 0.2f, 0.95f};
const glm::vec4 kCubeColour{0.35f, 0.85f, 1.0f, 1.0f};
const glm::vec4 kSeedColour{1.0f, 0.95f, 0.3f, 1.0f};

glm::vec4 toGlm(const interaction::Rgba& c, double alphaGain = 1.0) {
  return {c.r, c.g, c.b, static_cast<float>(std::min(1.0, c.a * alphaGain))};
}

glm::dvec3 toGlm(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// Text centred on `px` (LabelDraw gives the centre; Overlay::text takes the baseline start).
void centredText(gfx::Overlay& overlay, const std::string& text, const Eigen::Vector2d& px, float size,
                 const glm::vec4& colour) {
  const float halfWidth = 0.28f * size * static_cast<float>(text.size());
  overlay.text(text,
               glm::vec2(static_cast<float>(px.x()) - halfWidth, static_cast<float>(px.y()) + 0.35f * size),
               size, colour);
}

interaction::SeedContourParams contourParams(const std::string& pointerTool, const gfx::Intrinsics& camera,
                                             const interaction::ContourRefineParams& refine) {
  interaction::SeedContourParams p;
  p.pointerTool = pointerTool;
  p.imageSize = cv::Size(camera.width, camera.height);
  p.contourSpacingPx = refine.spacingPx;
  return p;
}

interaction::PinholeProjection pinholeOf(const gfx::Intrinsics& camera) {
  return {camera.fx, camera.fy, camera.cx, camera.cy};
}

void append(interaction::EventList& to, interaction::EventList&& more) {
  for (interaction::Event& e : more) to.push_back(std::move(e));
}

}  // namespace

InteractionLayer::InteractionLayer(const interaction::MenuConfig& menu, const interaction::FovCircle& fov,
                                   interaction::ScanNavigator& scans, const std::string& pointerTool,
                                   const gfx::Intrinsics& camera, const interaction::VirtualCube& cube,
                                   const interaction::ContourRefineParams& refine)
    : menuConfig_(menu),
      fov_(fov),
      scans_(scans),
      camera_(camera),
      cube_(pointerTool, pinholeOf(camera), {}, cube),
      contour_(contourParams(pointerTool, camera, refine)),
      refiner_(refine, pinholeOf(camera), cv::Size(camera.width, camera.height)),
      carried_(pinholeOf(camera)) {
  if (menuConfig_.pointerTool.empty()) menuConfig_.pointerTool = pointerTool;
  menu_ = interaction::makeMenu(menuConfig_, fov_, scans_);
}

void InteractionLayer::setMenuMode(interaction::MenuMode mode) {
  menuConfig_.mode = mode;
  menu_ = interaction::makeMenu(menuConfig_, fov_, scans_);
}

void InteractionLayer::setMode(ToolMode mode, double tS, interaction::EventList& events) {
  if (mode == mode_) return;
  if (mode_ == ToolMode::Cube) {  // leaving the cube lets go of it
    interaction::EventList released = cube_.setCube(cube_.cube(), tS);
    events.insert(events.end(), released.begin(), released.end());
  }
  mode_ = mode;
  interaction::Event e{tS, "mode", {}};
  e.fields["mode"] = mode == ToolMode::Cube ? "cube" : "contour";
  events.push_back(e);
}

interaction::EventList InteractionLayer::update(const interaction::FrameInput& input, const cv::Mat& frame) {
  interaction::EventList events = menu_->update(input);
  interaction::EventList tool = mode_ == ToolMode::Cube ? cube_.update(input) : contour_.update(input);
  for (interaction::Event& e : tool) {
    if (e.type != "contour_closed") {
      events.push_back(std::move(e));
      continue;
    }
    // Held back by the refiner until the contour's final curve is known.
    refiner_.start(contour_, std::move(e), frame, input);
    carried_.setContour(*refiner_.current());
  }
  interaction::EventList refined = refiner_.poll(input.tS, waitForRefinement_);
  if (!refined.empty()) carried_.setContour(*refiner_.current());
  append(events, std::move(refined));
  return events;
}

interaction::EventList InteractionLayer::toggleAttach(double tS) {
  interaction::EventList events;
  if (refiner_.pending()) {
    append(events, refiner_.poll(tS, true));
    carried_.setContour(*refiner_.current());
  }
  append(events, carried_.toggle(cube_.cube(), tS));
  return events;
}

interaction::EventList InteractionLayer::setCube(const interaction::VirtualCube& cube, double tS) {
  const interaction::VirtualCube before = cube_.cube();
  interaction::EventList events = cube_.setCube(cube, tS);
  carried_.rebase(before, cube_.cube());
  return events;
}

interaction::EventList InteractionLayer::reset(const interaction::VirtualCube& cube, double tS) {
  interaction::EventList events = carried_.clear(cube_.cube(), tS);
  refiner_.reset();
  contour_.reset();
  append(events, cube_.setCube(cube, tS));
  return events;
}

void InteractionLayer::draw(gfx::Overlay& overlay) const {
  if (mode_ == ToolMode::Cube) {
    const interaction::CubeDraw d = cube_.draw();
    for (const interaction::CubeSegment& s : d.edges) {
      const std::array<glm::dvec3, 2> seg = {toGlm(s.aMm), toGlm(s.bMm)};
      glm::vec4 c = kCubeColour;
      c.a = static_cast<float>(s.alpha);
      overlay.polyline3D(seg, false, kCubeEdgePx, c, false);
    }
    auto label3D = [&](const interaction::CubeLabel& l) {
      if (l.anchorMm.z() <= camera_.nearMm) return;
      const glm::dvec2 px = gfx::projectToPixel(camera_, toGlm(l.anchorMm));
      overlay.text(l.text, glm::vec2(static_cast<float>(px.x) + 6.0f, static_cast<float>(px.y) - 6.0f),
                   kLabelPx, kLabelColour);
    };
    label3D(d.sideLabel);
    if (d.hereLabel) label3D(*d.hereLabel);
    if (d.grabbedPointMm)
      overlay.marker3D(toGlm(*d.grabbedPointMm), gfx::MarkerShape::Circle, 12.0f, 2.0f, kProgressColour,
                       false);
  }
  const interaction::ContourDrawing c = contour_.drawing();
  if (!carried_.attached()) {  // a carried contour has left its seeds
    for (const Eigen::Vector2d& p : c.seedsPx)
      overlay.marker(glm::dvec2(p.x(), p.y()), gfx::MarkerShape::Plus, 12.0f, 2.0f, kSeedColour);
  }
  if (c.provisionalSeedPx)
    overlay.marker(glm::dvec2(c.provisionalSeedPx->x(), c.provisionalSeedPx->y()), gfx::MarkerShape::Plus,
                   12.0f, 2.0f, kSeedColour * glm::vec4(1, 1, 1, 0.5f));
  if (const std::optional<interaction::ContourOutline> o = carried_.outline(cube_.cube())) {
    std::vector<glm::dvec2> line;
    line.reserve(o->px.size());
    for (const Eigen::Vector2d& p : o->px) line.emplace_back(p.x(), p.y());
    overlay.polyline(line, true, 2.0f, carried_.attached() ? kCubeColour : kSeedColour);
    centredText(overlay, o->label, o->labelPx, kLabelPx, kLabelColour);
  }
  const interaction::MenuDraw m = menu_->draw();
  const glm::dvec2 centre(m.centre.x(), m.centre.y());
  for (const interaction::SectorDraw& s : m.sectors)
    overlay.sector(centre, s.innerR, s.outerR, s.startDeg, s.endDeg,
                   toGlm(s.colour, s.highlighted ? kHighlightAlphaGain : 1.0));
  for (const interaction::LabelDraw& l : m.labels) centredText(overlay, l.text, l.px, kLabelPx, kLabelColour);
  if (m.progress)
    overlay.arc(centre, m.progress->radius, m.progress->startDeg, m.progress->endDeg, 4.0f, kProgressColour);
  if (m.status) centredText(overlay, m.status->text, m.status->px, kLabelPx, kProgressColour);
}

}  // namespace ts::viewer
