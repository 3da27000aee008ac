#pragma once
// Checks a JSON value against experiments/experiment.schema.json and returns it in canonical form
// (quantities converted to SI numbers, defaults filled in). It understands the subset of JSON
// Schema that file uses: $ref to #/$defs, type, properties, required, additionalProperties, enum,
// minimum, maximum, exclusiveMinimum, exclusiveMaximum, items, minItems, default, plus two gsx
// keywords: "x-unit", the SI unit of a quantity that may also be written as "500 kPa", and
// "x-refused", the reason a key named there cannot be given (a continued run's box).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "experiment/diagnostics.hpp"

namespace gsx::experiment {

class SchemaValidator {
 public:
  explicit SchemaValidator(nlohmann::json schema);
  // Validates `value` against the sub-schema `schema` (a node of this validator's document),
  // reporting problems under `path`; returns the canonical value (null where it was invalid).
  nlohmann::json canonicalize(const nlohmann::json& schema, const nlohmann::json& value,
                              const std::string& path, Diagnostics& diagnostics) const;
  const nlohmann::json& root() const { return schema_; }
  // The sub-schema at a dotted path below `schema` ("loading.confining_stress"), if any.
  std::optional<nlohmann::json> find_dotted(const nlohmann::json& schema,
                                            const std::string& dotted) const;
  // Every dotted path of a leaf (non-object) value below `schema`, for "did you mean".
  std::vector<std::string> leaf_paths(const nlohmann::json& schema) const;
  // Follows $ref, merging the keywords written beside it into its target.
  nlohmann::json resolve(const nlohmann::json& schema) const;

 private:
  nlohmann::json schema_;
};

// The schema compiled into the binary (generated from experiments/experiment.schema.json).
const SchemaValidator& experiment_schema();

}  // namespace gsx::experiment
