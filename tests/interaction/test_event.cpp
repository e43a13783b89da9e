#include "app/interaction/event.hpp"

#include <gtest/gtest.h>

namespace ts::interaction {

TEST(Event, OneLineWithTimeAndTypeFirstAndFieldsInOrder) {
  Event e{2.5334, "menu_activated", {}};
  e.fields["item"] = "CT";
  e.fields["path"] = "main/CT";
  e.fields["mode"] = "dwell";
  EXPECT_EQ(e.toJsonLine(), R"({"t":2.533,"type":"menu_activated","item":"CT","path":"main/CT","mode":"dwell"})");
}

}  // namespace ts::interaction
