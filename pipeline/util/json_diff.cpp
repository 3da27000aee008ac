#include "util/json_diff.hpp"

#include <set>

namespace gsx::util {

std::vector<std::string> json_differences(const nlohmann::json& before, const nlohmann::json& after,
                                          const std::string& prefix) {
  std::vector<std::string> differences;
  if (before.is_object() && after.is_object()) {
    std::set<std::string> names;
    for (const auto& [name, value] : before.items()) names.insert(name);
    for (const auto& [name, value] : after.items()) names.insert(name);
    for (const auto& name : names) {
      const std::string path = prefix.empty() ? name : prefix + "." + name;
      const nlohmann::json old_value = before.contains(name) ? before[name] : nlohmann::json();
      const nlohmann::json new_value = after.contains(name) ? after[name] : nlohmann::json();
      const auto below = json_differences(old_value, new_value, path);
      differences.insert(differences.end(), below.begin(), below.end());
    }
    return differences;
  }
  if (before != after) {
    differences.push_back((prefix.empty() ? std::string("(value)") : prefix) + ": " +
                          (before.is_null() ? "unset" : before.dump()) + " -> " +
                          (after.is_null() ? "unset" : after.dump()));
  }
  return differences;
}

}  // namespace gsx::util
