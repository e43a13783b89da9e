// --calibration files (docs/CALIBRATION.md): the one reader, running the
// markup pre-check before OpenCV's FileStorage (YAML, XML or JSON by content).
#include "app/camera/camera_file.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = ts::fuzz::writeScratchFile(data, size, "cam.yml");
  const auto model = ts::camera::loadCameraModel(path);
  if (!model) ts::fuzz::requireOneLine(model.error());
  return 0;
}
