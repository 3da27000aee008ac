#pragma once
// `gsx report`: the paper's figures of one experiment (report/paper_figures.hpp) as SVG and PNG,
// and DIR/figures/index.html, one page with every figure, the experiment, each run's parameters
// and provenance, and the SQL behind each figure. Opens from the file system, no server or
// network. A figure whose SVG is byte for byte the one on disk (and whose PNG exists) is left.
#include <filesystem>
#include <string>
#include <vector>

#include "report/paper_figures.hpp"

namespace gsx::report {

struct ReportResult {
  std::vector<std::string> written;    // files written
  std::vector<std::string> unchanged;  // figures left as they were
  std::vector<FigureProblem> missing;  // figures that apply but lack data
  std::vector<FigureProblem> not_applicable;
};

ReportResult write_report(store::Database& db, const std::string& experiment,
                          const std::filesystem::path& workdir,
                          const std::filesystem::path& figures_dir, const ReportOptions& options);

// The HTML page's text for the figures drawn (those in `figures_dir` named by `figures`).
std::string report_page(store::Database& db, const std::string& experiment,
                        const PaperFigures& figures, const std::vector<std::string>& quick_looks);

}  // namespace gsx::report
