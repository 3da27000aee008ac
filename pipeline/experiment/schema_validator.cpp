#include "experiment/schema_validator.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "experiment/units.hpp"
#include "util/did_you_mean.hpp"
#include "util/embedded_text.hpp"

namespace gsx::experiment {
namespace {

using nlohmann::json;

// -0 as 0, so that the same physics gives the same stage keys (their JSON dumps "-0.0"). JSON's
// integer and float spellings of one value (1 and 1.0) still dump differently: making them one
// would change the key of every finished stage, including those of defaults written as integers.
json without_negative_zero(const json& value) {
  return value.is_number_float() && value.get<double>() == 0.0 ? json(0.0) : value;
}

std::string type_name(const json& value) {
  if (value.is_number_integer()) return "integer";
  if (value.is_number()) return "number";
  return value.type_name();
}

bool has_type(const json& value, const std::string& type) {
  if (type == "object") return value.is_object();
  if (type == "array") return value.is_array();
  if (type == "string") return value.is_string();
  if (type == "boolean") return value.is_boolean();
  if (type == "integer") {
    return value.is_number_integer() ||
           (value.is_number_float() && std::floor(value.get<double>()) == value.get<double>());
  }
  if (type == "number") return value.is_number();
  return type == "null" && value.is_null();
}

bool matches_any_type(const json& schema, const json& value) {
  if (!schema.contains("type")) return true;
  const json& type = schema["type"];
  if (type.is_string()) return has_type(value, type.get<std::string>());
  return std::any_of(type.begin(), type.end(),
                     [&](const json& t) { return has_type(value, t.get<std::string>()); });
}

std::string expected_types(const json& schema) {
  const json& type = schema["type"];
  if (type.is_string()) return type.get<std::string>();
  std::vector<std::string> names;
  for (const auto& t : type) names.push_back(t.get<std::string>());
  return fmt::format("{}", fmt::join(names, " or "));
}

std::string format_number(double x) {
  return fmt::format("{:g}", x);
}

void check_range(const json& schema, double x, const std::string& unit, const std::string& path,
                 Diagnostics& diagnostics) {
  const std::string suffix = unit.empty() ? "" : " " + unit;
  if (schema.contains("minimum") && x < schema["minimum"].get<double>()) {
    diagnostics.add(path, fmt::format("must be >= {}{} (got {}{})",
                                      format_number(schema["minimum"].get<double>()), suffix,
                                      format_number(x), suffix));
  }
  if (schema.contains("exclusiveMinimum") && x <= schema["exclusiveMinimum"].get<double>()) {
    diagnostics.add(path, fmt::format("must be > {}{} (got {}{})",
                                      format_number(schema["exclusiveMinimum"].get<double>()),
                                      suffix, format_number(x), suffix));
  }
  if (schema.contains("maximum") && x > schema["maximum"].get<double>()) {
    diagnostics.add(path, fmt::format("must be <= {}{} (got {}{})",
                                      format_number(schema["maximum"].get<double>()), suffix,
                                      format_number(x), suffix));
  }
  if (schema.contains("exclusiveMaximum") && x >= schema["exclusiveMaximum"].get<double>()) {
    diagnostics.add(path, fmt::format("must be < {}{} (got {}{})",
                                      format_number(schema["exclusiveMaximum"].get<double>()),
                                      suffix, format_number(x), suffix));
  }
}

}  // namespace

SchemaValidator::SchemaValidator(json schema) : schema_(std::move(schema)) {}

json SchemaValidator::resolve(const json& schema) const {
  if (!schema.contains("$ref")) return schema;
  const std::string ref = schema["$ref"].get<std::string>();
  // Keywords beside a $ref (a default, a description, a tighter bound) refine its target.
  json merged = resolve(schema_.at(json::json_pointer(ref.substr(1))));
  for (const auto& [keyword, value] : schema.items()) {
    if (keyword != "$ref") merged[keyword] = value;
  }
  return merged;
}

json SchemaValidator::canonicalize(const json& schema_in, const json& value,
                                   const std::string& path, Diagnostics& diagnostics) const {
  const json schema = resolve(schema_in);
  // A key the schema names only to say why it cannot be given there (x-refused: the reason).
  if (schema.contains("x-refused")) {
    diagnostics.add(path, schema["x-refused"].get<std::string>());
    return nullptr;
  }
  if (schema.contains("x-unit")) {
    const std::string unit = schema["x-unit"].get<std::string>();
    double x = 0.0;
    if (value.is_number()) {
      x = value.get<double>();
    } else if (value.is_string()) {
      std::string reason;
      const auto parsed = parse_quantity(value.get<std::string>(), unit, reason);
      if (!parsed) {
        diagnostics.add(path, reason);
        return nullptr;
      }
      x = *parsed;
    } else {
      diagnostics.add(path, fmt::format("must be a number in {} or a string such as \"1 {}\" "
                                        "(got {})",
                                        unit, accepted_units(unit).back(), type_name(value)));
      return nullptr;
    }
    if (!std::isfinite(x)) {
      diagnostics.add(path, "must be finite");
      return nullptr;
    }
    check_range(schema, x, unit, path, diagnostics);
    return without_negative_zero(x);
  }
  if (!matches_any_type(schema, value)) {
    diagnostics.add(path,
                    fmt::format("must be {} (got {})", expected_types(schema), type_name(value)));
    return nullptr;
  }
  if (schema.contains("enum") &&
      std::find(schema["enum"].begin(), schema["enum"].end(), value) == schema["enum"].end()) {
    std::vector<std::string> allowed;
    for (const auto& option : schema["enum"]) allowed.push_back(option.dump());
    std::string reason =
        fmt::format("must be one of {} (got {})", fmt::join(allowed, ", "), value.dump());
    if (value.is_string()) {
      std::vector<std::string> names;
      for (const auto& option : schema["enum"]) {
        if (option.is_string()) names.push_back(option.get<std::string>());
      }
      if (auto guess = util::closest_match(value.get<std::string>(), names)) {
        reason += fmt::format("; did you mean \"{}\"?", *guess);
      }
    }
    diagnostics.add(path, reason);
    return nullptr;
  }
  if (value.is_number()) {
    const std::size_t problems_before = diagnostics.items().size();
    check_range(schema, value.get<double>(), "", path, diagnostics);
    if (diagnostics.items().size() > problems_before) return nullptr;
    if (has_type(value, "integer") && schema.value("type", json()) == "integer") {
      // 2^63 is exactly representable as a double; anything from it up would wrap (a seed of
      // 1e19 stored as -2^63, and every seed past 2^63 the same packing).
      constexpr double kTwoTo63 = 9223372036854775808.0;
      const double x = value.get<double>();
      if (x >= kTwoTo63 || x < -kTwoTo63 ||
          (value.is_number_unsigned() &&
           value.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX))) {
        diagnostics.add(path, fmt::format("{} does not fit a 64-bit integer (at most {})",
                                          value.dump(), INT64_MAX));
        return nullptr;
      }
      return value.is_number_float() ? json(static_cast<std::int64_t>(x))
                                     : json(value.get<std::int64_t>());
    }
    return without_negative_zero(value);
  }
  if (value.is_array()) {
    if (schema.contains("minItems") && value.size() < schema["minItems"].get<std::size_t>()) {
      diagnostics.add(path, fmt::format("must have at least {} item(s)",
                                        schema["minItems"].get<std::size_t>()));
    }
    if (!schema.contains("items")) return value;
    json out = json::array();
    for (std::size_t i = 0; i < value.size(); ++i) {
      out.push_back(canonicalize(schema["items"], value[i], pointer_append(path, std::to_string(i)),
                                 diagnostics));
    }
    return out;
  }
  if (!value.is_object()) return value;
  json out = json::object();
  const json properties = schema.value("properties", json::object());
  std::vector<std::string> known;
  for (const auto& [name, sub] : properties.items()) known.push_back(name);
  for (const auto& name : schema.value("required", json::array())) {
    if (!value.contains(name.get<std::string>())) {
      diagnostics.add(path, fmt::format("missing required key \"{}\"", name.get<std::string>()));
    }
  }
  for (const auto& [name, sub_value] : value.items()) {
    const std::string sub_path = pointer_append(path, name);
    if (properties.contains(name)) {
      out[name] = canonicalize(properties[name], sub_value, sub_path, diagnostics);
    } else if (schema.contains("additionalProperties") &&
               schema["additionalProperties"].is_object()) {
      out[name] = canonicalize(schema["additionalProperties"], sub_value, sub_path, diagnostics);
    } else if (schema.value("additionalProperties", true) == false) {
      std::string reason = "unknown key";
      if (auto guess = util::closest_match(name, known)) {
        reason += fmt::format("; did you mean \"{}\"?", *guess);
      } else {
        reason += fmt::format("; allowed here: {}", fmt::join(known, ", "));
      }
      diagnostics.add(sub_path, reason);
    } else {
      out[name] = sub_value;
    }
  }
  for (const auto& [name, sub] : properties.items()) {
    if (out.contains(name)) continue;
    const json resolved = resolve(sub);
    if (resolved.contains("default")) {
      out[name] =
          canonicalize(resolved, resolved["default"], pointer_append(path, name), diagnostics);
    } else if (resolved.value("type", json()) == "object" && !resolved.contains("required") &&
               resolved.contains("properties")) {
      out[name] = canonicalize(resolved, json::object(), pointer_append(path, name), diagnostics);
    }
  }
  return out;
}

std::optional<json> SchemaValidator::find_dotted(const json& schema,
                                                 const std::string& dotted) const {
  json node = resolve(schema);
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = dotted.find('.', start);
    const std::string name =
        dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!node.contains("properties") || !node["properties"].contains(name)) return std::nullopt;
    node = resolve(node["properties"][name]);
    if (dot == std::string::npos) return node;
    start = dot + 1;
  }
}

std::vector<std::string> SchemaValidator::leaf_paths(const json& schema) const {
  std::vector<std::string> paths;
  const json node = resolve(schema);
  if (!node.contains("properties")) return paths;
  for (const auto& [name, sub] : node["properties"].items()) {
    const json resolved = resolve(sub);
    if (resolved.contains("x-refused")) continue;
    if (resolved.contains("properties")) {
      for (const auto& below : leaf_paths(resolved)) paths.push_back(name + "." + below);
    } else {
      paths.push_back(name);
    }
  }
  return paths;
}

const SchemaValidator& experiment_schema() {
  static const SchemaValidator validator(json::parse(embedded::experiment_schema_json()));
  return validator;
}

}  // namespace gsx::experiment
