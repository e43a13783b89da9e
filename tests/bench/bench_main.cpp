// The benchmarks' main: Google Benchmark under the heap policy of the
// product's own main (core/process_memory.hpp), so what they time is what the
// toolsight binary runs.
#include <benchmark/benchmark.h>

#include "core/process_memory.hpp"

int main(int argc, char** argv) {
  ts::configureHeap();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
