// Scans benchmarks (issue 4): reading the 96-slice phantom CT series into a
// volume (target <= 0.5 s), against plain GDCM decoding of the same files as
// the baseline.
#include <benchmark/benchmark.h>
#include <gdcmImageReader.h>
#include <unistd.h>

#include <filesystem>

#include "scans/dicom_writer.hpp"
#include "scans/phantom.hpp"
#include "scans/series_volume.hpp"

namespace {
namespace fs = std::filesystem;

struct PhantomCtFiles {
  fs::path dir;
  std::vector<fs::path> files;
  PhantomCtFiles() {
    dir = fs::temp_directory_path() / ("toolsight-bench-ct-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    for (const auto& s : ts::scans::phantom::ctSlices()) {
      files.push_back(dir / ("CT" + std::to_string(s.header.instanceNumber)));
      if (!ts::scans::writeScanImage(s, files.back()).ok()) std::abort();
    }
  }
  ~PhantomCtFiles() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

const PhantomCtFiles& ctFiles() {
  static const PhantomCtFiles f;
  return f;
}

void BM_ReadPhantomSeries(benchmark::State& state) {
  const auto& files = ctFiles().files;
  for (auto _ : state) {
    auto v = ts::scans::loadSeriesVolume(files);
    if (!v) state.SkipWithError(v.message().c_str());
    benchmark::DoNotOptimize(v);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(files.size()));
}
BENCHMARK(BM_ReadPhantomSeries)->Unit(benchmark::kMillisecond)->UseRealTime();

// Baseline: GDCM reads and decodes the same files, nothing else.
void BM_ReadPhantomSeriesGdcmOnly(benchmark::State& state) {
  const auto& files = ctFiles().files;
  std::vector<char> buffer;
  for (auto _ : state) {
    for (const auto& f : files) {
      gdcm::ImageReader r;
      r.SetFileName(f.string().c_str());
      if (!r.Read()) state.SkipWithError("read failed");
      buffer.resize(r.GetImage().GetBufferLength());
      r.GetImage().GetBuffer(buffer.data());
      benchmark::DoNotOptimize(buffer.data());
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(files.size()));
}
BENCHMARK(BM_ReadPhantomSeriesGdcmOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PhantomCtVolumeInMemory(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(ts::scans::phantom::ctVolume());
}
BENCHMARK(BM_PhantomCtVolumeInMemory)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

void BM_VolumeToUint16(benchmark::State& state) {
  const auto v = ts::scans::phantom::ctVolume();
  for (auto _ : state) benchmark::DoNotOptimize(ts::scans::toUint16(v));
}
BENCHMARK(BM_VolumeToUint16)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
