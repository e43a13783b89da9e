#include "app/interaction/event.hpp"

#include <cmath>

namespace ts::interaction {

namespace {

// Fields are measurements: 4 decimals (0.1 µm, 1e-4 px) say all they hold, and
// keep the lines short and free of binary noise (5.6000000000000005).
constexpr double kFieldScale = 1e4;

nlohmann::ordered_json rounded(const nlohmann::ordered_json& v) {
  if (v.is_number_float()) return std::round(v.get<double>() * kFieldScale) / kFieldScale;
  if (v.is_array() || v.is_object()) {
    nlohmann::ordered_json out = v;
    for (auto& item : out) item = rounded(item);
    return out;
  }
  return v;
}

}  // namespace

std::string Event::toJsonLine() const {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  j["t"] = std::round(t * 1000.0) / 1000.0;
  j["type"] = type;
  for (const auto& [key, value] : fields.items()) j[key] = rounded(value);
  return j.dump();
}

}  // namespace ts::interaction
