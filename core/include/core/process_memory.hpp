#pragma once
// The process's heap policy. Frames, images and DICOM volumes are large,
// short-lived buffers. glibc's default serves each such block with a mapping
// of its own (above a threshold it raises as larger blocks are freed) and gives
// the mapping back when the block is freed, so the next frame's buffer is
// faulted in page by page again: on a virtual machine that is most of the
// simulator's CPU time. The default policy serves them from the heap and keeps
// them there, so a freed buffer is reused by the next frame (batch work: track,
// sim, report, the tests). A run of hours (the viewer) takes longRun(): there
// reuse across its threads fragments the heaps and resident memory grows
// (docs/VIEWER.md, Long runs), so image-sized blocks are mapped on their own
// and the free pages handed back periodically (releaseFreeHeapPages).
#include <cstddef>

namespace ts {

struct HeapPolicy {
  // Blocks of at least this size are mapped on their own and unmapped when freed
  // (fixing it also stops glibc from raising it). glibc's maximum, 32 MiB: every
  // frame-sized block comes from the heap.
  std::size_t mapThresholdBytes = std::size_t{32} << 20;
  // Free space at a heap's top beyond this goes back to the system at once.
  std::size_t trimThresholdBytes = std::size_t{1} << 30;

  // Image-sized blocks (>= 1 MiB) mapped on their own and unmapped when freed,
  // the heaps' top trimmed beyond glibc's default 128 KiB.
  static HeapPolicy longRun() { return {std::size_t{1} << 20, std::size_t{128} << 10}; }
};

// Applies the policy (process-wide; every main calls it as it starts, the
// viewer's session again with longRun()).
void configureHeap(const HeapPolicy& policy = {});

// Returns the heaps' free pages to the system (glibc malloc_trim); takes a few
// milliseconds at most, for periodic use off the frame's critical path.
void releaseFreeHeapPages();

}  // namespace ts
