#include "app/interaction/event.hpp"

#include <cmath>

namespace ts::interaction {

std::string Event::toJsonLine() const {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  j["t"] = std::round(t * 1000.0) / 1000.0;
  j["type"] = type;
  for (const auto& [key, value] : fields.items()) j[key] = value;
  return j.dump();
}

}  // namespace ts::interaction
