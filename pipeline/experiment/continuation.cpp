#include "experiment/continuation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "experiment/physics_checks.hpp"

namespace gsx::experiment {
namespace {

using nlohmann::json;

// Dotted paths of the leaves of `object`, under `prefix`.
void leaf_paths(const json& object, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [key, value] : object.items()) {
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    if (value.is_object()) {
      leaf_paths(value, path, out);
    } else {
      out.push_back(path);
    }
  }
}

// The values a continuation sets, as dotted paths of the configuration ("shear.velocity").
std::vector<std::string> continued_paths(const json& continuation) {
  std::vector<std::string> paths;
  for (const char* part : {"shear", "plates", "outputs"}) {
    if (continuation.contains(part)) leaf_paths(continuation.at(part), part, paths);
  }
  return paths;
}

// The source's segments that fit in from_displacement (a relative tolerance keeps 0.3 / 0.1 at 3).
double segments_in(const json& config) {
  return config.at("continuation").at("from_displacement").get<double>() /
         config.at("shear").at("segment_displacement").get<double>();
}

}  // namespace

bool is_continued(const json& config) {
  return config.contains("continuation");
}

json source_configuration(const json& config) {
  json source = config;
  source.erase("continuation");
  return source;
}

json sheared_configuration(const json& config) {
  if (!is_continued(config)) return config;
  const json& continuation = config.at("continuation");
  json sheared = source_configuration(config);
  for (const auto& path : continued_paths(continuation)) {
    set_dotted(sheared, path, get_dotted(continuation, path));
  }
  return sheared;
}

std::size_t shared_segment_count(const json& config) {
  return static_cast<std::size_t>(std::llround(segments_in(config)));
}

void check_continuation(const RunSpec& run, Diagnostics& errors, Diagnostics& warnings) {
  const json& c = run.config;
  if (!is_continued(c)) return;
  const std::string in_run = run.label == "base" ? "" : fmt::format(" (run {})", run.label);
  // A sweep or series may set continuation keys that the base's continuation does not have.
  const json& given = c.at("continuation");
  bool complete = true;
  for (const char* required : {"/from_displacement", "/shear/displacement",
                               "/perturbation/amplitude", "/perturbation/seed"}) {
    const json::json_pointer pointer(required);
    if (pointer.parent_pointer().to_string() == "/perturbation" &&
        !given.contains("perturbation")) {
      continue;
    }
    if (given.contains(pointer)) continue;
    std::string dotted = std::string(required).substr(1);
    std::replace(dotted.begin(), dotted.end(), '/', '.');
    errors.add(
        value_pointer(run, "continuation"),
        fmt::format("continuation.{} is missing: a continuation needs from_displacement and "
                    "shear.displacement, a perturbation both amplitude and seed; set them in "
                    "base.continuation{}",
                    dotted, in_run));
    complete = false;
  }
  if (!complete) return;
  const double from = c.at("continuation").at("from_displacement").get<double>();
  const double segment = c.at("shear").at("segment_displacement").get<double>();
  const double source_end = c.at("shear").at("displacement").get<double>();
  const double segments = segments_in(c);
  if (std::llround(segments) < 1 || std::abs(segments - std::round(segments)) > 1e-9 * segments) {
    errors.add(value_pointer(run, "continuation.from_displacement"),
               fmt::format("{:g} m is not a whole number of the source's segments "
                           "(shear.segment_displacement {:g} m): a continuation starts where a "
                           "source segment ends, whose state is kept{}",
                           from, segment, in_run));
  }
  if (from > source_end * (1 + 1e-12)) {
    errors.add(value_pointer(run, "continuation.from_displacement"),
               fmt::format("{:g} m is past the end of the source's shear (shear.displacement "
                           "{:g} m){}",
                           from, source_end, in_run));
  }
  const json& continuation = c.at("continuation");
  if (c.at("shear").at("drive_stiffness").get<double>() > 0 &&
      continuation.at("shear").contains("velocity") &&
      continuation.at("shear").at("velocity") != c.at("shear").at("velocity")) {
    errors.add(value_pointer(run, "continuation.shear.velocity"),
               "cannot change under a drive spring (shear.drive_stiffness > 0): the driver's "
               "position is the velocity times the shear's time, so it would jump" +
                   in_run);
  }
  if (continuation.contains("perturbation")) {
    const double amplitude = continuation.at("perturbation").at("amplitude").get<double>();
    const double d_min = c.at("particles").at("diameter_min").get<double>();
    if (!(amplitude < 0.005 * d_min)) {
      errors.add(value_pointer(run, "continuation.perturbation.amplitude"),
                 fmt::format("{:g} m is not below 0.01 of the smallest grain radius ({:g} m): a "
                             "perturbation, not a rearrangement{}",
                             amplitude, 0.005 * d_min, in_run));
    }
  }
  // The continued configuration is a configuration like any other; its problems are reported at
  // the continuation's values where it set them.
  RunSpec continued = run;
  continued.config = sheared_configuration(c);
  for (const auto& path : continued_paths(continuation)) {
    continued.origins[path] = value_pointer(run, "continuation." + path);
  }
  continued.shear_velocity = continued.config.at("shear").at("velocity").get<double>();
  check_run_physics(continued, errors, warnings);
}

}  // namespace gsx::experiment
