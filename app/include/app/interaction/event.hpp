#pragma once
// One entry of the session's event log (docs/EVENTS.md): the stream time of
// the frame on which it happened, its type, and its fields in a fixed order.
// Serialised as one JSON object per line: {"t": 2.533, "type": "...", ...}.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ts::interaction {

struct Event {
  double t = 0;      // s of stream time
  std::string type;  // e.g. "seed_added", "menu_activated"
  nlohmann::ordered_json fields = nlohmann::ordered_json::object();

  // {"t": <t rounded to ms>, "type": ..., <fields in insertion order>}
  [[nodiscard]] std::string toJsonLine() const;
};

using EventList = std::vector<Event>;

}  // namespace ts::interaction
