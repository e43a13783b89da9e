#pragma once
// Values written to the event log are rounded to a fixed resolution, so that
// the log reads the same across compilers and replays (a position to 0.01 mm
// is 0.01, not 0.010000000000000231).
#include <cmath>

namespace ts::interaction {

// v rounded to the nearest multiple of step (step > 0).
inline double roundToStep(double v, double step) { return std::round(v / step) * step; }

}  // namespace ts::interaction
