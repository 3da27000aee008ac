#include "synthetic_stages.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "util/atomic_file.hpp"
#include "util/sha256.hpp"
#include "util/tsv.hpp"

namespace gsx::testing {
namespace {

using nlohmann::json;
using stages::StageContext;

// A deterministic number in [0, 1) from a text and an index.
double noise(const std::string& text, std::size_t index) {
  const std::string h = util::sha256_hex(text + "/" + std::to_string(index));
  return static_cast<double>(std::stoull(h.substr(0, 13), nullptr, 16)) / 4503599627370496.0;
}

bool env_is(const char* name, const std::string& kind) {
  const char* value = std::getenv(name);
  return value != nullptr && kind == value;
}

void maybe_fail(StageContext& context) {
  const std::string kind(dag::kind_name(context.spec().kind));
  if (env_is("GSX_SYNTHETIC_FAIL", kind) &&
      context.spec().params.dump().find("\"confining_stress\":2000000.0") != std::string::npos) {
    throw std::runtime_error("synthetic failure of " + kind + " (GSX_SYNTHETIC_FAIL)");
  }
  const auto marker = context.directory() / "failed_once";
  if (env_is("GSX_SYNTHETIC_FAIL_ONCE", kind) && !std::filesystem::exists(marker)) {
    util::write_file_atomically(marker, "");
    throw std::runtime_error("synthetic first-attempt failure of " + kind);
  }
}

void pass_through(StageContext& context) {
  maybe_fail(context);
  context.write_artifact("state.txt", context.spec().key + "\n");
}

// 50 rows per segment in chunks of 10, checkpointing after each chunk.
void synthetic_shear(StageContext& context) {
  maybe_fail(context);
  constexpr std::size_t kRows = 50, kChunk = 10;
  const char* chunk_ms = std::getenv("GSX_SYNTHETIC_CHUNK_MS");
  const auto pause = std::chrono::milliseconds(chunk_ms ? std::atoi(chunk_ms) : 15);
  const auto work = context.work_directory();
  const auto rows_path = work / "rows.tsv";
  const auto resume_path = work / "resume.json";
  std::size_t done = 0;
  if (std::filesystem::exists(resume_path) && std::filesystem::exists(rows_path)) {
    const json resume = json::parse(util::read_text_file(resume_path));
    done = resume["rows"].get<std::size_t>();
    spdlog::info("synthetic shear resumes from its checkpoint at row {}", done);
    std::filesystem::resize_file(rows_path, resume["bytes"].get<std::uintmax_t>());
  } else {
    util::write_file_atomically(
        rows_path,
        util::tsv_line({"step", "time", "shear_displacement", "mu", "normal_stress", "shear_stress",
                        "thickness", "porosity", "z_mean", "kinetic_energy", "inertial_number"}));
  }
  const std::size_t segment = context.params()["segment"].get<std::size_t>();
  const std::string& key = context.spec().key;
  while (done < kRows) {
    std::string rows;
    for (std::size_t r = done; r < done + kChunk; ++r) {
      const std::size_t step = segment * kRows + r;
      const double t = 1e-6 * static_cast<double>(step);
      const double mu = 0.4 + 0.05 * noise(key, r);
      rows += util::tsv_line({std::to_string(step), util::tsv_number(t), util::tsv_number(6e-3 * t),
                              util::tsv_number(mu), "500000", util::tsv_number(mu * 5e5),
                              util::tsv_number(5e-4 + 1e-6 * noise(key, r + 1000)), "0.4", "4.5",
                              "1e-12", "1e-05"});
    }
    std::this_thread::sleep_for(pause);
    {
      std::ofstream out(rows_path, std::ios::app | std::ios::binary);
      out << rows;
    }
    done += kChunk;
    util::write_file_atomically(
        resume_path, json{{"rows", done}, {"bytes", std::filesystem::file_size(rows_path)}}.dump());
    context.report_progress(static_cast<double>(done) / kRows, "synthetic shear");
    if (context.stop_requested() && done < kRows) throw stages::StageInterrupted();
  }
  context.publish_artifact(rows_path, "time_series.tsv");
  context.add_table("time_series", "time_series.tsv");
  std::filesystem::remove_all(work);
}

void synthetic_analyze(StageContext& context) {
  maybe_fail(context);
  const auto& shear = context.inputs().at(0);
  const auto table = util::read_tsv(shear.directory / "time_series.tsv");
  const auto t = table.numbers("time");
  const auto step = table.numbers("step");
  std::string rows = util::tsv_line(
      {"snapshot", "step", "time", "shear_displacement", "nodes", "contacts", "b_mean", "b_max",
       "b_p50", "b_p90", "b_p99", "z_mean", "rattler_fraction", "components", "largest_component",
       "mean_path_length", "pe_total", "b_ccdf_json"});
  for (std::size_t i = 0; i < t.size(); i += 10) {
    const double b = 0.01 + 0.01 * noise(context.spec().key, i);
    rows += util::tsv_line({std::to_string(static_cast<long>(step[i]) / 10),
                            std::to_string(static_cast<long>(step[i])), util::tsv_number(t[i]),
                            util::tsv_number(6e-3 * t[i]), "100", "220", util::tsv_number(b),
                            util::tsv_number(10 * b), util::tsv_number(b), util::tsv_number(2 * b),
                            util::tsv_number(5 * b), "4.4", "0.05", "1", "100", "6.5", "",
                            "[[1e-8,1.0]]"});
  }
  context.write_artifact("network.tsv", rows);
  context.add_table("network_measures", "network.tsv");
}

void synthetic_events(StageContext& context) {
  maybe_fail(context);
  std::string rows = util::tsv_line({"event_index", "t_start", "t_end", "mu_before", "mu_after",
                                     "mu_drop", "b_mean_before", "b_mean_peak"});
  std::size_t index = 0;
  for (const auto& input : context.inputs()) {
    if (input.spec.kind != dag::StageKind::shear) continue;
    const auto table = util::read_tsv(input.directory / "time_series.tsv");
    const auto t = table.numbers("time");
    const auto mu = table.numbers("mu");
    for (std::size_t i = 1; i < mu.size(); ++i) {
      if (mu[i - 1] - mu[i] < 0.04) continue;
      rows +=
          util::tsv_line({std::to_string(index++), util::tsv_number(t[i - 1]),
                          util::tsv_number(t[i]), util::tsv_number(mu[i - 1]),
                          util::tsv_number(mu[i]), util::tsv_number(mu[i - 1] - mu[i]), "", ""});
    }
  }
  context.write_artifact("events.tsv", rows);
  context.add_table("slip_events", "events.tsv");
}

void synthetic_report(StageContext& context) {
  maybe_fail(context);
  context.write_artifact("summary.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\"/>\n");
}

}  // namespace

void register_synthetic_stages(stages::StageKindRegistry& registry) {
  using dag::StageKind;
  registry.set(StageKind::pack, pass_through);
  registry.set(StageKind::consolidate, pass_through);
  registry.set(StageKind::shear, synthetic_shear);
  registry.set(StageKind::analyze, synthetic_analyze);
  registry.set(StageKind::events, synthetic_events);
  registry.set(StageKind::report, synthetic_report);
}

}  // namespace gsx::testing
