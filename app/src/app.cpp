// Anchor translation unit for toolsight_app (module sources are added by
// app/src/<module>/CMakeLists.txt).
#include "app/version.hpp"
namespace ts {
const char* appVersion() { return kVersion; }
}  // namespace ts
