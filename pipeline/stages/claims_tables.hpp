#pragma once
// The claims statistics of a run (stages/claims_statistics.hpp) as the TSV files the events stage
// loads into their tables (results_schema/migrations/007_claims_statistics.sql): one function a
// table, each returning the file's text with its header.
#include <string>

#include "stages/claims_statistics.hpp"

namespace gsx::stages {

std::string slip_event_scores_tsv(const ClaimsStatistics& claims);
std::string epoch_statistics_tsv(const ClaimsStatistics& claims);
std::string epoch_profiles_tsv(const ClaimsStatistics& claims);
std::string stick_trends_tsv(const ClaimsStatistics& claims);
std::string precursor_skill_tsv(const ClaimsStatistics& claims);
std::string precursor_roc_tsv(const ClaimsStatistics& claims);

}  // namespace gsx::stages
