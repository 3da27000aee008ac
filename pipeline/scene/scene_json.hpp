#pragma once
// Reading typed values out of scene JSON while collecting problems with their JSON pointers.
// Shared by the explicit-scene parser and the section parsers that extend it.
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "experiment/diagnostics.hpp"
#include "gsx/dem/types.hpp"

namespace gsx::scene {

class JsonReader {
 public:
  explicit JsonReader(experiment::Diagnostics& diagnostics) : diagnostics_(diagnostics) {}

  void problem(const std::string& path, std::string reason) {
    diagnostics_.add(path, std::move(reason));
  }
  // True if `value` is an object; reports "must be an object" otherwise.
  bool object(const nlohmann::json& value, const std::string& path);
  // Reports every key of `object` not in `allowed`, with the closest allowed key as a hint.
  void no_unknown_keys(const nlohmann::json& object, const std::string& path,
                       std::initializer_list<std::string_view> allowed);
  // The member `key` of `object`, or nullptr (reported when `required`).
  const nlohmann::json* member(const nlohmann::json& object, const std::string& path,
                               const std::string& key, bool required);
  // A number (SI) or a string with a unit converting to `si_unit` ("m", "s", "Pa", ...).
  // An empty si_unit means dimensionless: numbers only.
  std::optional<double> quantity(const nlohmann::json& value, const std::string& path,
                                 std::string_view si_unit);
  // An array of three quantities.
  std::optional<dem::Vec3> vector3(const nlohmann::json& value, const std::string& path,
                                   std::string_view si_unit);
  std::optional<std::string> string(const nlohmann::json& value, const std::string& path);
  std::optional<bool> boolean(const nlohmann::json& value, const std::string& path);

 private:
  experiment::Diagnostics& diagnostics_;
};

// "/a" + "b" -> "/a/b" (RFC 6901 escaping); index overload for arrays.
std::string child(const std::string& path, const std::string& key);
std::string child(const std::string& path, std::size_t index);

}  // namespace gsx::scene
