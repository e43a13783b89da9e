#include <gtest/gtest.h>

#include "app/interaction/event.hpp"

namespace ts::interaction {

TEST(Event, OneLineWithTimeAndTypeFirstAndFieldsInOrder) {
  Event e{2.5334, "menu_activated", {}};
  e.fields["item"] = "CT";
  e.fields["path"] = "main/CT";
  e.fields["mode"] = "dwell";
  EXPECT_EQ(e.toJsonLine(),
            R"({"t":2.533,"type":"menu_activated","item":"CT","path":"main/CT","mode":"dwell"})");
}

TEST(Event, FloatingFieldsAreRoundedToFourDecimalsAtEveryDepth) {
  Event e{1.0, "seed_added", {}};
  e.fields["x"] = 5.6000000000000005;
  e.fields["centre_mm"] = {8.008000000000001, -5.02749, 75.0};
  e.fields["seeds"] = 3;
  EXPECT_EQ(e.toJsonLine(),
            R"({"t":1.0,"type":"seed_added","x":5.6,"centre_mm":[8.008,-5.0275,75.0],"seeds":3})");
}

}  // namespace ts::interaction
