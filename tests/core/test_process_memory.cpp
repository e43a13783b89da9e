// The heap policy (core/process_memory.hpp): a frame-sized buffer freed and
// allocated again reuses the same pages (no page faults); the long-run policy
// and the periodic release hand them back (the next use faults them in again). Page faults are
// counted with getrusage; sanitizers replace malloc, so there the policy is moot.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstddef>
#include <memory>

#include "core/process_memory.hpp"

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

constexpr std::size_t kFrameBytes = std::size_t{4} << 20;  // a 640x480 float RGB image is 3.5 MiB
constexpr long kPages = static_cast<long>(kFrameBytes / 4096);

long minorFaults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

// Allocates a frame, writes every page, frees it; returns the page faults taken.
long faultsOfOneFrame() {
  const long before = minorFaults();
  {
    auto frame = std::make_unique<unsigned char[]>(kFrameBytes);  // value-initialised: every page written
    EXPECT_EQ(frame[kFrameBytes - 1], 0);
  }
  return minorFaults() - before;
}

TEST(HeapPolicy, AFreedFrameIsReusedWithoutFaultingItsPagesInAgain) {
  if (kSanitized) GTEST_SKIP() << "the sanitizer's allocator replaces glibc's";
  ts::configureHeap();
  (void)faultsOfOneFrame();  // warm-up: the heap grows once
  EXPECT_LT(faultsOfOneFrame(), kPages / 16);
  EXPECT_LT(faultsOfOneFrame(), kPages / 16);
}

TEST(HeapPolicy, ALongRunHandsAFreedFrameBackAtOnce) {
  if (kSanitized) GTEST_SKIP() << "the sanitizer's allocator replaces glibc's";
  ts::configureHeap(ts::HeapPolicy::longRun());
  (void)faultsOfOneFrame();
  EXPECT_GT(faultsOfOneFrame(), kPages / 2);
  ts::configureHeap();
}

TEST(HeapPolicy, ReleasingFreePagesHandsTheFrameBack) {
  if (kSanitized) GTEST_SKIP() << "the sanitizer's allocator replaces glibc's";
  ts::configureHeap();
  (void)faultsOfOneFrame();
  ts::releaseFreeHeapPages();
  EXPECT_GT(faultsOfOneFrame(), kPages / 2);
}

}  // namespace
