// The main every test executable is linked with: GoogleTest under the heap
// policy of the product's own main (core/process_memory.hpp), so the tests run
// the code as the toolsight binary does.
#include <gtest/gtest.h>

#include "core/process_memory.hpp"

int main(int argc, char** argv) {
  ts::configureHeap();
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
