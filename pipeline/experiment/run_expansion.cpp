#include "experiment/run_expansion.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <gsx/dem/layer_params.hpp>

#include "experiment/continuation.hpp"

namespace gsx::experiment {
namespace {

using nlohmann::json;

struct Variant {
  std::string label_part;
  std::map<std::string, json> values;
  std::map<std::string, std::string> origins;
};

std::string format_value(const json& value) {
  if (value.is_number_float()) return fmt::format("{:g}", value.get<double>());
  if (value.is_string()) return value.get<std::string>();
  return value.dump();
}

// The cartesian product of the sweep, in key order, the last key varying fastest.
std::vector<Variant> sweep_points(const json& sweep) {
  std::vector<Variant> points{Variant{}};
  for (const auto& [key, values] : sweep.items()) {
    std::vector<Variant> next;
    for (const auto& point : points) {
      for (std::size_t i = 0; i < values.size(); ++i) {
        Variant v = point;
        v.values[key] = values[i];
        v.origins[key] = pointer_append(pointer_append("/sweep", key), std::to_string(i));
        v.label_part += (v.label_part.empty() ? "" : " ") + key + "=" + format_value(values[i]);
        next.push_back(std::move(v));
      }
    }
    points = std::move(next);
  }
  return points;
}

std::vector<Variant> series_variants(const json& canonical) {
  if (!canonical.contains("series")) return {Variant{}};
  std::vector<Variant> variants;
  const json& series = canonical.at("series");
  for (std::size_t k = 0; k < series.size(); ++k) {
    Variant v;
    v.label_part = series[k].at("label").get<std::string>();
    for (const auto& [key, value] : series[k].at("set").items()) {
      v.values[key] = value;
      v.origins[key] = pointer_append("/series/" + std::to_string(k) + "/set", key);
    }
    variants.push_back(std::move(v));
  }
  return variants;
}

json configure(const json& base, const Variant& sample, const Variant& point) {
  json config = base;
  for (const auto& [key, value] : sample.values) set_dotted(config, key, value);
  for (const auto& [key, value] : point.values) set_dotted(config, key, value);
  return config;
}

}  // namespace

std::vector<RunSpec> expand_runs(const json& canonical, Diagnostics& diagnostics) {
  const json& base = canonical.at("base");
  const auto points = sweep_points(canonical.value("sweep", json::object()));
  const auto samples = series_variants(canonical);
  json protocols = canonical.value("protocols", json::array());
  const bool explicit_protocols = !protocols.empty();
  if (!explicit_protocols) protocols.push_back(json{{"protocol", json()}});

  std::vector<RunSpec> runs;
  for (const auto& sample : samples) {
    for (const auto& point : points) {
      for (std::size_t p = 0; p < protocols.size(); ++p) {
        const json& protocol = protocols[p];
        RunSpec run;
        run.config = configure(base, sample, point);
        run.origins = sample.origins;
        for (const auto& [key, origin] : point.origins) run.origins[key] = origin;
        json& loading = run.config["loading"];
        if (explicit_protocols) {
          loading["protocol"] = protocol["protocol"];
          run.origins["loading.protocol"] = "/protocols/" + std::to_string(p) + "/protocol";
          loading.erase("normal_force");
          if (protocol.contains("normal_force")) {
            loading["normal_force"] = protocol["normal_force"];
            run.origins["loading.normal_force"] =
                "/protocols/" + std::to_string(p) + "/normal_force";
          }
          if (protocol.contains("force_from")) {
            const std::string reference = protocol.at("force_from").get<std::string>();
            const auto it = std::find_if(samples.begin(), samples.end(), [&](const Variant& v) {
              return v.label_part == reference;
            });
            if (it == samples.end()) {
              diagnostics.add("/protocols/" + std::to_string(p) + "/force_from",
                              fmt::format("no series variant is labelled \"{}\"", reference));
              continue;
            }
            // The reference variant under constant pressure carries sigma times its x-z area.
            const json reference_config = configure(base, *it, point);
            const dem::LayerLoad reference_load{
                dem::LoadingProtocol::kConstantPressure,
                reference_config.at("loading").at("confining_stress").get<double>(), 0};
            loading["normal_force"] =
                dem::applied_load(reference_load, reference_config.at("box").at("lx").get<double>(),
                                  reference_config.at("box").at("lz").get<double>());
            run.origins["loading.normal_force"] = "/protocols/" + std::to_string(p) + "/force_from";
          }
        }
        run.protocol = loading.at("protocol").get<std::string>();
        if (run.protocol == "constant_pressure") loading.erase("normal_force");
        run.sample_label = sample.label_part.empty()
                               ? std::nullopt
                               : std::optional<std::string>(sample.label_part);
        std::string label = sample.label_part.empty() ? "" : "sample=" + sample.label_part;
        if (!point.label_part.empty()) label += (label.empty() ? "" : " ") + point.label_part;
        if (explicit_protocols)
          label += (label.empty() ? "" : " ") + std::string("protocol=") + run.protocol;
        run.label = label.empty() ? "base" : label;
        run.confining_stress = loading.at("confining_stress").get<double>();
        if (loading.contains("normal_force"))
          run.normal_force = loading.at("normal_force").get<double>();
        // A continued run is known by the velocity it continues at.
        run.shear_velocity =
            sheared_configuration(run.config).at("shear").at("velocity").get<double>();
        run.n_particles = run.config.at("particles").at("count").get<std::int64_t>();
        run.seed = run.config.at("seed").get<std::int64_t>();
        runs.push_back(std::move(run));
      }
    }
  }
  return runs;
}

}  // namespace gsx::experiment
