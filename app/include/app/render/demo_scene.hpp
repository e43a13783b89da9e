#pragma once
// The embedded demo: what `toolsight demo` (and tools/demo) renders with no
// input files — a synthetic laparoscopic view with a tracked tool, the
// virtual cube, a seed contour and the ring menu.
#include <opencv2/core.hpp>

#include "core/result.hpp"
#include "engine/context_fwd.hpp"

namespace ts::render {

// Deterministic synthetic tissue (folds, vessels, glints, scope vignette).
cv::Mat syntheticTissue(int width, int height);

Result<cv::Mat> renderDemo(const gfx::Context& ctx, int width, int height);

}  // namespace ts::render
