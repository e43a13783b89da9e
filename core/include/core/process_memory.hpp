#pragma once
// The process's heap policy for long runs (the viewer's 10-minute soak, issue 11 §4).
// Images, DICOM volumes and video frames are large, short-lived buffers allocated
// on one thread and freed on another; with glibc's default policy the threshold
// above which a block is mapped on its own rises to the largest block ever
// freed, after which such buffers are carved from the heaps and the freed space
// stays resident between long-lived small blocks.
#include <cstddef>

namespace ts {

struct HeapPolicy {
  // Blocks of at least this size are mapped on their own and returned to the
  // system when freed (fixing it also stops glibc from raising it).
  std::size_t mapThresholdBytes = std::size_t{1} << 20;
};

// Applies the policy (process-wide; the viewer calls it as it starts).
void configureHeap(const HeapPolicy& policy = {});

// Returns the heaps' free pages to the system (glibc malloc_trim); takes a few
// milliseconds at most, for periodic use off the frame's critical path.
void releaseFreeHeapPages();

}  // namespace ts
