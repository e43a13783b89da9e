#pragma once
// Registers the "sim:" scheme with the viewer (app/src/cli/view_sim_source.cpp).
#include "app/viewer/viewer_source.hpp"

namespace ts::cli {

void registerSimSourceForViewer();

}  // namespace ts::cli
