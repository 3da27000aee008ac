#include "experiment/experiment.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <set>

#include "experiment/continuation.hpp"
#include "experiment/physics_checks.hpp"
#include "experiment/run_expansion.hpp"
#include "experiment/schema_validator.hpp"
#include "util/atomic_file.hpp"
#include "util/did_you_mean.hpp"
#include "util/embedded_text.hpp"
#include "util/json_input.hpp"
#include "util/sha256.hpp"

namespace gsx::experiment {
namespace {

using nlohmann::json;

// Checks the dotted parameter names of a sweep or series variant and canonicalizes their values.
json canonical_assignments(const SchemaValidator& schema, const json& assignments,
                           const std::string& path, bool values_are_lists,
                           Diagnostics& diagnostics) {
  const json& configuration = schema.root()["$defs"]["configuration"];
  const auto known = schema.leaf_paths(configuration);
  json out = json::object();
  for (const auto& [key, value] : assignments.items()) {
    const std::string key_path = pointer_append(path, key);
    const auto sub = schema.find_dotted(configuration, key);
    if (!sub || sub->contains("properties")) {
      std::string reason = "unknown parameter \"" + key + "\"";
      if (auto guess = util::closest_match(key, known)) {
        reason += fmt::format("; did you mean \"{}\"?", *guess);
      } else {
        reason += "; use a dotted path into base such as \"loading.confining_stress\"";
      }
      diagnostics.add(key_path, reason);
      continue;
    }
    if (!values_are_lists) {
      out[key] = schema.canonicalize(*sub, value, key_path, diagnostics);
      continue;
    }
    if (!value.is_array()) continue;  // the schema has said it must be a list
    json values = json::array();
    std::set<std::string> seen;
    for (std::size_t i = 0; i < value.size(); ++i) {
      const std::string item_path = pointer_append(key_path, std::to_string(i));
      json canonical = schema.canonicalize(*sub, value[i], item_path, diagnostics);
      if (!seen.insert(canonical.dump()).second) {
        diagnostics.add(item_path, "repeats an earlier value of this sweep");
      }
      values.push_back(std::move(canonical));
    }
    out[key] = std::move(values);
  }
  return out;
}

// Reads only what is there: a const json's operator[] on a missing key is undefined behaviour
// (found by fuzz/experiment_fuzzer: a protocol without "protocol"), so every look-up below is
// contains() and at().
void check_series_and_protocols(const SchemaValidator& schema, json& canonical,
                                const json& document, Diagnostics& diagnostics) {
  const auto is_string_at = [](const json& object, const char* key) {
    return object.is_object() && object.contains(key) && object.at(key).is_string();
  };
  std::set<std::string> labels;
  if (canonical.contains("series") && canonical.at("series").is_array()) {
    for (std::size_t k = 0; k < canonical.at("series").size(); ++k) {
      json& variant = canonical.at("series").at(k);
      const std::string path = "/series/" + std::to_string(k);
      if (!is_string_at(variant, "label")) continue;
      if (!labels.insert(variant.at("label").get<std::string>()).second) {
        diagnostics.add(path + "/label", "repeats the label of an earlier variant");
      }
      const json::json_pointer given_set(path + "/set");
      if (!variant.contains("set") || !variant.at("set").is_object() ||
          !document.contains(given_set)) {
        continue;
      }
      variant["set"] =
          canonical_assignments(schema, document.at(given_set), path + "/set", false, diagnostics);
      for (const auto& [key, value] : variant.at("set").items()) {
        if (canonical.contains("sweep") && canonical.at("sweep").contains(key)) {
          diagnostics.add(pointer_append(path + "/set", key),
                          "is also swept in /sweep; set it in one place");
        }
      }
    }
  }
  if (!canonical.contains("protocols") || !canonical.at("protocols").is_array()) return;
  for (std::size_t p = 0; p < canonical.at("protocols").size(); ++p) {
    const json& protocol = canonical.at("protocols").at(p);
    const std::string path = "/protocols/" + std::to_string(p);
    if (!is_string_at(protocol, "protocol")) continue;
    const std::string name = protocol.at("protocol").get<std::string>();
    const bool force = protocol.contains("normal_force");
    const bool from = protocol.contains("force_from");
    if (name == "constant_pressure" && (force || from)) {
      diagnostics.add(path,
                      "constant_pressure takes its load from loading.confining_stress; "
                      "remove normal_force and force_from");
    } else if (name == "constant_force" && force == from) {
      diagnostics.add(path, "constant_force needs exactly one of normal_force and force_from");
    } else if (is_string_at(protocol, "force_from") &&
               !labels.count(protocol.at("force_from").get<std::string>())) {
      const std::string wanted = protocol.at("force_from").get<std::string>();
      std::vector<std::string> names(labels.begin(), labels.end());
      std::string reason = fmt::format("no series variant is labelled \"{}\"", wanted);
      if (auto guess = util::closest_match(wanted, names)) {
        reason += fmt::format("; did you mean \"{}\"?", *guess);
      }
      diagnostics.add(path + "/force_from", reason);
    }
  }
}

SlurmSettings slurm_settings(const json& section) {
  SlurmSettings slurm;
  slurm.partition = section.value("partition", "");
  slurm.account = section.value("account", "");
  slurm.qos = section.value("qos", "");
  if (section.contains("time_limit")) {
    for (const auto& [kind, seconds] : section.at("time_limit").items()) {
      slurm.time_limit_seconds[kind] = seconds.get<double>();
    }
  }
  slurm.signal_before_limit_seconds = section.at("signal_before_limit").get<double>();
  slurm.extra_args = section.at("extra_args").get<std::vector<std::string>>();
  return slurm;
}

void check_name(const std::string& name, Diagnostics& diagnostics) {
  if (const auto problem = name_problem(name)) diagnostics.add("/name", *problem);
}

}  // namespace

// The name is the default workdir's last component (runs/<name>) and part of SLURM job names:
// one safe path component, so that "/tmp/x", "../../x" or "" cannot put a workdir elsewhere.
std::optional<std::string> name_problem(const std::string& name) {
  const bool safe_characters = std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
  });
  if (name.empty() || name.size() > 100 || !safe_characters || name.front() == '.' ||
      name.front() == '-') {
    return fmt::format(
        "\"{}\" is not a usable name: 1 to 100 letters, digits, '.', '_' or '-', "
        "not starting with '.' or '-' (it names the workdir runs/<name>)",
        name);
  }
  return std::nullopt;
}

std::string base_pointer(const std::string& dotted) {
  std::string pointer = "/base/" + dotted;
  std::replace(pointer.begin() + 6, pointer.end(), '.', '/');
  return pointer;
}

void set_dotted(json& config, const std::string& dotted, const json& value) {
  json* node = &config;
  std::size_t start = 0;
  for (std::size_t dot = dotted.find('.'); dot != std::string::npos;
       start = dot + 1, dot = dotted.find('.', start)) {
    node = &(*node)[dotted.substr(start, dot - start)];
  }
  (*node)[dotted.substr(start)] = value;
}

const json& get_dotted(const json& config, const std::string& dotted) {
  const json* node = &config;
  std::size_t start = 0;
  for (std::size_t dot = dotted.find('.'); dot != std::string::npos;
       start = dot + 1, dot = dotted.find('.', start)) {
    node = &node->at(dotted.substr(start, dot - start));
  }
  return node->at(dotted.substr(start));
}

Experiment parse_experiment(const std::string& text, const std::string& source) {
  Diagnostics diagnostics;
  json document;
  try {
    document = util::parse_user_json(text);
  } catch (const util::JsonInputError& e) {
    diagnostics.add(e.pointer(), e.what());
    throw InvalidExperiment(source, std::move(diagnostics));
  }
  const SchemaValidator& schema = experiment_schema();
  json canonical = schema.canonicalize(schema.root(), document, "", diagnostics);
  if (document.is_object() && document.contains("sweep") && canonical["sweep"].is_object()) {
    canonical["sweep"] =
        canonical_assignments(schema, document["sweep"], "/sweep", true, diagnostics);
  }
  if (canonical.is_object()) check_series_and_protocols(schema, canonical, document, diagnostics);
  if (canonical.is_object() && canonical["name"].is_string()) {
    check_name(canonical["name"].get<std::string>(), diagnostics);
  }
  if (!diagnostics.empty()) throw InvalidExperiment(source, std::move(diagnostics));

  Experiment experiment;
  experiment.name = canonical.at("name").get<std::string>();
  experiment.source = source;
  experiment.runs = expand_runs(canonical, diagnostics);
  Diagnostics warnings;
  std::set<std::string> reported;
  Diagnostics run_errors;
  for (const auto& run : experiment.runs) {
    check_run_physics(run, run_errors, warnings);
    check_continuation(run, run_errors, warnings);
  }
  for (const auto& problem : run_errors.items()) {
    if (reported.insert(problem.path + problem.reason).second) {
      diagnostics.add(problem.path, problem.reason);
    }
  }
  std::set<std::string> labels;
  for (const auto& run : experiment.runs) {
    if (!labels.insert(run.label).second) diagnostics.add("/", "two runs share label " + run.label);
  }
  if (!diagnostics.empty()) throw InvalidExperiment(source, std::move(diagnostics));
  experiment.warnings = warnings.items();
  experiment.shear_threads = canonical.at("execution").at("shear_threads").get<int>();
  experiment.analyze_threads = canonical.at("execution").at("analyze_threads").get<int>();
  experiment.prune_snapshots = canonical.at("execution").at("prune_snapshots").get<bool>();
  experiment.executor = canonical.at("execution").at("executor").get<std::string>();
  experiment.slurm = slurm_settings(canonical.at("execution").at("slurm"));
  experiment.hash = util::sha256_hex(canonical.dump());
  experiment.canonical = std::move(canonical);
  return experiment;
}

Experiment load_experiment_file(const std::filesystem::path& path) {
  std::string text;
  try {
    text = util::read_text_file(path);
  } catch (const std::exception&) {
    Diagnostics diagnostics;
    diagnostics.add("/", "cannot read the file");
    throw InvalidExperiment(path.string(), std::move(diagnostics));
  }
  return parse_experiment(text, path.string());
}

Experiment load_quickstart_experiment() {
  return parse_experiment(std::string(embedded::quickstart_experiment_json()),
                          "<embedded quickstart>");
}

}  // namespace gsx::experiment
