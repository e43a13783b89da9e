#pragma once
// Lengths as the cube shows them, in labels and warnings: mm to 0.1 mm ("100.0").
#include <cstdio>
#include <string>

namespace ts::interaction {

inline std::string mmText(double mm) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", mm);
  return buf;
}

}  // namespace ts::interaction
