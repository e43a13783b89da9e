// A recording's own files (`toolsight view --replay DIR`, docs/VIEWER.md),
// read before any frame is decoded. The first byte modulo 3 picks the file
// (so a corpus file starts with the digit), the rest is its content:
// 0 recording.toml (the manifest), 1 switch.csv, 2 frames.csv.
#include <cmath>

#include "app/frames/recording_source.hpp"
#include "app/viewer/replay_source.hpp"
#include "fuzz_support.hpp"

namespace {

enum class RecordingFile : std::uint8_t { kManifest, kSwitch, kStamps, kCount };

void readManifest(const std::uint8_t* data, std::size_t size) {
  ts::fuzz::writeScratchFile(data, size, ts::viewer::RecordingFiles::kManifest);
  const auto manifest = ts::viewer::readRecordingManifest(ts::fuzz::scratchDir());
  if (!manifest) {
    ts::fuzz::requireOneLine(manifest.error());
    return;
  }
  ts::fuzz::require(manifest->fps > 0);
}

void readSwitch(const std::uint8_t* data, std::size_t size) {
  const auto file = ts::fuzz::writeScratchFile(data, size, ts::viewer::RecordingFiles::kSwitch);
  const auto recorded = ts::viewer::RecordedSwitch::load(file);
  if (!recorded) {
    ts::fuzz::requireOneLine(recorded.error());
    return;
  }
  for (const double tMs : {-1.0, 0.0, 33.3, 1e9, std::nan("")}) (void)recorded->stateAt(tMs);
}

void readStamps(const std::uint8_t* data, std::size_t size) {
  const auto file = ts::fuzz::writeScratchFile(data, size, ts::frames::RecordingLayout::kStamps);
  const auto stamps = ts::frames::readFrameStamps(file);
  if (!stamps) {
    ts::fuzz::requireOneLine(stamps.error());
    return;
  }
  for (std::size_t i = 1; i < stamps->size(); ++i)
    ts::fuzz::require((*stamps)[i].timeMs > (*stamps)[i - 1].timeMs);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto file = static_cast<RecordingFile>(data[0] % static_cast<std::uint8_t>(RecordingFile::kCount));
  if (file == RecordingFile::kManifest) readManifest(data + 1, size - 1);
  if (file == RecordingFile::kSwitch) readSwitch(data + 1, size - 1);
  if (file == RecordingFile::kStamps) readStamps(data + 1, size - 1);
  return 0;
}
