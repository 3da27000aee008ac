#include "scene/scene_json.hpp"

#include <cmath>
#include <vector>

#include "experiment/units.hpp"
#include "util/did_you_mean.hpp"

namespace gsx::scene {

std::string child(const std::string& path, const std::string& key) {
  return experiment::pointer_append(path, key);
}
std::string child(const std::string& path, std::size_t index) {
  return path + "/" + std::to_string(index);
}

bool JsonReader::object(const nlohmann::json& value, const std::string& path) {
  if (value.is_object()) return true;
  problem(path, "must be an object");
  return false;
}

void JsonReader::no_unknown_keys(const nlohmann::json& object, const std::string& path,
                                 std::initializer_list<std::string_view> allowed) {
  std::vector<std::string> names(allowed.begin(), allowed.end());
  for (const auto& [key, value] : object.items()) {
    bool known = false;
    for (const auto& name : names) known = known || name == key;
    if (known) continue;
    std::string reason = "unknown key";
    if (const auto hint = util::closest_match(key, names))
      reason += " (did you mean \"" + *hint + "\"?)";
    problem(child(path, key), reason);
  }
}

const nlohmann::json* JsonReader::member(const nlohmann::json& object, const std::string& path,
                                         const std::string& key, bool required) {
  const auto it = object.find(key);
  if (it != object.end()) return &*it;
  if (required) problem(child(path, key), "is required");
  return nullptr;
}

std::optional<double> JsonReader::quantity(const nlohmann::json& value, const std::string& path,
                                           std::string_view si_unit) {
  if (value.is_number()) {
    const double x = value.get<double>();
    if (std::isfinite(x)) return x;
    problem(path, "must be a finite number");
    return std::nullopt;
  }
  if (value.is_string() && !si_unit.empty()) {
    std::string reason;
    if (const auto x = experiment::parse_quantity(value.get<std::string>(), si_unit, reason))
      return x;
    problem(path, reason);
    return std::nullopt;
  }
  problem(path, si_unit.empty()
                    ? "must be a number"
                    : "must be a number in " + std::string(si_unit) + " or a string with a unit");
  return std::nullopt;
}

std::optional<dem::Vec3> JsonReader::vector3(const nlohmann::json& value, const std::string& path,
                                             std::string_view si_unit) {
  if (!value.is_array() || value.size() != 3) {
    problem(path, "must be an array of 3 numbers");
    return std::nullopt;
  }
  dem::Vec3 v;
  bool ok = true;
  for (std::size_t a = 0; a < 3; ++a) {
    const auto x = quantity(value[a], child(path, a), si_unit);
    ok = ok && x.has_value();
    if (x) v[static_cast<int>(a)] = *x;
  }
  if (!ok) return std::nullopt;
  return v;
}

std::optional<std::string> JsonReader::string(const nlohmann::json& value,
                                              const std::string& path) {
  if (value.is_string()) return value.get<std::string>();
  problem(path, "must be a string");
  return std::nullopt;
}

std::optional<bool> JsonReader::boolean(const nlohmann::json& value, const std::string& path) {
  if (value.is_boolean()) return value.get<bool>();
  problem(path, "must be true or false");
  return std::nullopt;
}

}  // namespace gsx::scene
