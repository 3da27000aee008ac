#pragma once
// The paper's claims as statistics of one run (issue 23; docs/pipeline.md, "Statistics of a
// run"): its slip events in classes (major slips and microslips), superposed-epoch statistics of
// each class for b-bar, its parts and the coordination variants, h and mu (windows on both sides
// of every slip, a null at random stick times); the stick phase pooled over cycles; and b-bar as
// a warning of a major slip (ROC, AUC, lead times) beside the baselines mu, h and the time since
// the last slip. Pure functions of the signals (stages/slip_statistics.hpp).
#include <gsx/network/epoch_statistics.hpp>
#include <gsx/network/precursor_skill.hpp>
#include <gsx/network/slip_events.hpp>
#include <gsx/network/stick_trend.hpp>
#include <span>
#include <string>
#include <vector>

#include "stages/slip_statistics.hpp"

namespace gsx::stages {

struct ClaimsOptions {
  double steady_strain = 0;     // events and samples from this shear strain on (displacement / h)
  double major_mu_drop = 0.04;  // a drop of at least this is a major slip
  double micro_mu_drop = 0.02;  // below this a microslip; between the two "intermediate"
  network::EpochOptions epoch;
  network::StickTrendOptions trend;
  network::PrecursorOptions precursor;
  double detrend_window = 2e-3;  // s, of the causal running median of b_detrended
  double slope_window = 50e-6;   // s, of b_slope
};

// "major", "intermediate" or "micro".
std::string event_class(double mu_drop, const ClaimsOptions& options);

struct ClassEpochs {
  std::string event_class;  // a class, or "all"
  std::string signal;
  std::vector<std::size_t> events;  // their indices among the run's events (steady ones only)
  network::EpochResult result;
};

struct StickTrendRow {
  std::string signal;
  network::StickTrend trend;
};

struct PrecursorRow {
  std::string score;
  std::vector<network::HorizonSkill> skill;  // per horizon
  std::vector<network::LogisticGain> gain;   // per horizon; empty for mu itself
};

struct ClaimsStatistics {
  std::vector<std::string> event_classes;  // per event of the run (all of them)
  std::vector<ClassEpochs> epochs;
  std::vector<StickTrendRow> trends;
  std::vector<PrecursorRow> precursors;
};

ClaimsStatistics claims_statistics(const RunSignals& signals,
                                   std::span<const network::SlipEvent> events,
                                   const ClaimsOptions& options);

}  // namespace gsx::stages
