#include "app/commands/json_measurements.h"

#include <nlohmann/json.hpp>

namespace attache::cli {

namespace {

constexpr const char* kSecondsSuffix = "_seconds";

void strip(nlohmann::json& j) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end();) {
      if (is_measurement_key(it.key())) {
        it = j.erase(it);
      } else {
        strip(*it);
        ++it;
      }
    }
  } else if (j.is_array()) {
    for (nlohmann::json& element : j) strip(element);
  }
}

}  // namespace

bool is_measurement_key(const std::string& key) {
  const std::string suffix = kSecondsSuffix;
  return key == "seconds" || key == "peak_memory_bytes" ||
         (key.size() > suffix.size() &&
          key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0);
}

std::string strip_measurements(const std::string& json_text, int indent) {
  nlohmann::json j = nlohmann::json::parse(json_text);
  strip(j);
  return j.dump(indent);
}

}  // namespace attache::cli
