#include "core/process_memory.hpp"

#include <malloc.h>

namespace ts {

void configureHeap(const HeapPolicy& policy) {
  (void)mallopt(M_MMAP_THRESHOLD, static_cast<int>(policy.mapThresholdBytes));
  (void)mallopt(M_TRIM_THRESHOLD, static_cast<int>(policy.trimThresholdBytes));
}

void releaseFreeHeapPages() { (void)malloc_trim(0); }

}  // namespace ts
