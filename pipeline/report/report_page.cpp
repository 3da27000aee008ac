#include "report/report_page.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "report/chart.hpp"
#include "util/atomic_file.hpp"

namespace gsx::report {
namespace {

namespace fs = std::filesystem;

constexpr const char* kDigestsFile = "report_digests.json";

std::string html_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string describe(const FigureQuery& q) {
  std::string params;
  for (const auto& [name, value] : q.params) params += fmt::format("\n--   :{} = {}", name, value);
  return fmt::format("-- {}{}\n{}", q.name, params.empty() ? "" : "\n-- parameters:" + params,
                     q.sql);
}

std::string runs_table(store::Database& db, const std::string& experiment) {
  auto rows = db.prepare(
      "SELECT r.run_label, coalesce(r.sample_label, ''), r.protocol, r.confining_stress, "
      "r.n_particles, r.lx, r.ly, r.lz, r.shear_velocity, "
      "coalesce(json_extract(r.config_json, '$.shear.drive_stiffness'), 0), "
      "min(p.gsx_version), min(p.git_commit), min(s.physics_version), sum(p.wall_seconds), "
      "sum(p.cpu_seconds), count(DISTINCT rs.stage_key) "
      "FROM runs r JOIN experiments e USING (experiment_id) "
      // A continued run's source segments are its source's cost, not its own.
      "JOIN run_stages rs ON rs.run_id = r.run_id AND rs.role NOT LIKE 'source/%' "
      "JOIN stages s ON s.stage_key = rs.stage_key "
      "LEFT JOIN provenance p ON p.stage_key = rs.stage_key "
      "WHERE e.name = ? AND e.last_run_at = (SELECT max(last_run_at) FROM experiments "
      "WHERE name = e.name) GROUP BY r.run_id ORDER BY r.run_id");
  rows.bind(1, experiment);
  std::string html =
      "<table><tr><th>run</th><th>sample</th><th>protocol</th><th>&sigma; (MPa)</th>"
      "<th>grains</th><th>l<sub>x</sub> &times; l<sub>y</sub> &times; l<sub>z</sub> (mm)</th>"
      "<th>v (mm/s)</th><th>drive</th><th>gsx</th><th>physics</th><th>stages</th>"
      "<th>wall (s)</th><th>CPU (s)</th></tr>\n";
  while (rows.step()) {
    const double spring = rows.column_double(9);
    html += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{:g}</td><td>{}</td><td>{:.3g} &times; {:.3g} "
        "&times; {:.3g}</td><td>{:g}</td><td>{}</td><td>{} ({})</td><td>{}</td><td>{}</td>"
        "<td>{:.0f}</td><td>{:.0f}</td></tr>\n",
        html_escape(rows.column_text(0)), html_escape(rows.column_text(1)),
        html_escape(rows.column_text(2)), rows.column_double(3) / 1e6, rows.column_int(4),
        1e3 * rows.column_double(5), 1e3 * rows.column_double(6), 1e3 * rows.column_double(7),
        1e3 * rows.column_double(8),
        spring > 0 ? fmt::format("spring {:g} N/m (departs from the paper)", spring)
                   : std::string("displacement control"),
        html_escape(rows.column_text(10)), html_escape(rows.column_text(11).substr(0, 10)),
        html_escape(rows.column_text(12)), rows.column_int(15), rows.column_double(13),
        rows.column_double(14));
  }
  return html + "</table>\n";
}

std::string experiment_description(store::Database& db, const std::string& experiment) {
  auto row = db.prepare(
      "SELECT canonical_json FROM experiments WHERE name = ? ORDER BY last_run_at DESC LIMIT 1");
  row.bind(1, experiment);
  if (!row.step()) return "";
  const auto j = nlohmann::json::parse(row.column_text(0), nullptr, false);
  return j.is_object() && j.contains("description") ? j["description"].get<std::string>() : "";
}

}  // namespace

std::string report_page(store::Database& db, const std::string& experiment,
                        const PaperFigures& figures, const std::vector<std::string>& quick_looks) {
  std::string html = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
      "<title>gsx report: {0}</title>\n<style>\n"
      "body {{ font-family: sans-serif; max-width: 60em; margin: 2em auto; color: #222; }}\n"
      "img {{ max-width: 100%; border: 1px solid #ddd; }}\n"
      "table {{ border-collapse: collapse; font-size: 90%; }}\n"
      "td, th {{ border: 1px solid #ccc; padding: 2px 6px; }}\n"
      "pre {{ background: #f6f6f6; padding: 0.5em; overflow-x: auto; }}\n"
      "</style></head><body>\n<h1>{0}</h1>\n<p>{1}</p>\n<h2>Runs</h2>\n{2}",
      html_escape(experiment), html_escape(experiment_description(db, experiment)),
      runs_table(db, experiment));
  html += "<h2>Figures</h2>\n<ul>\n";
  for (const PaperFigure& f : figures.figures) {
    html += fmt::format("<li><a href=\"#{0}\">{0}</a></li>\n", html_escape(f.name));
  }
  html += "</ul>\n";
  for (const PaperFigure& f : figures.figures) {
    html += fmt::format(
        "<h3 id=\"{0}\">{0}</h3>\n<p>{1}</p>\n<p><a href=\"{0}.svg\"><img src=\"{0}.png\" "
        "alt=\"{0}\"></a><br><a href=\"{0}.svg\">SVG</a> &middot; <a href=\"{0}.png\">PNG</a>"
        "</p>\n<details><summary>The SQL behind it</summary>\n",
        html_escape(f.name), html_escape(f.caption));
    for (const FigureQuery& q : f.queries) html += "<pre>" + html_escape(describe(q)) + "</pre>\n";
    html += "</details>\n";
  }
  if (!figures.missing.empty() || !figures.not_applicable.empty()) {
    html += "<h2>Not drawn</h2>\n<ul>\n";
    for (const auto& p : figures.missing) {
      html += fmt::format("<li>{}: {} (data missing)</li>\n", html_escape(p.figure),
                          html_escape(p.message));
    }
    for (const auto& p : figures.not_applicable) {
      html += fmt::format("<li>{}: {}</li>\n", html_escape(p.figure), html_escape(p.message));
    }
    html += "</ul>\n";
  }
  if (!quick_looks.empty()) {
    html += "<h2>Quick looks (drawn by <code>gsx run</code>)</h2>\n";
    for (const std::string& q : quick_looks) {
      html += fmt::format("<p><a href=\"{0}.svg\"><img src=\"{0}.png\" alt=\"{0}\"></a></p>\n",
                          html_escape(q));
    }
  }
  return html + "</body></html>\n";
}

ReportResult write_report(store::Database& db, const std::string& experiment,
                          const fs::path& workdir, const fs::path& figures_dir,
                          const ReportOptions& options) {
  fs::create_directories(figures_dir);
  PaperFigures figures = paper_figures(db, experiment, workdir, options);
  ReportResult result;
  // What each figure showed when it was last drawn (chart_digest), to leave unchanged ones.
  const fs::path digests_file = figures_dir / kDigestsFile;
  nlohmann::json digests = nlohmann::json::object();
  if (fs::exists(digests_file)) {
    digests = nlohmann::json::parse(util::read_text_file(digests_file), nullptr, false);
    if (!digests.is_object()) digests = nlohmann::json::object();
  }
  for (const PaperFigure& f : figures.figures) {
    const fs::path svg = figures_dir / (f.name + ".svg");
    const fs::path png = figures_dir / (f.name + ".png");
    const std::string digest = chart_digest(f.chart);
    if (fs::exists(svg) && fs::exists(png) && digests.value(f.name, "") == digest) {
      result.unchanged.push_back(f.name);
      continue;
    }
    util::write_file_atomically(png, render_png(f.chart));
    util::write_file_atomically(svg, render_svg(f.chart));
    digests[f.name] = digest;
    result.written.push_back(svg.string());
    result.written.push_back(png.string());
  }
  util::write_file_atomically(digests_file, digests.dump(2) + "\n");
  std::vector<std::string> quick_looks;
  for (const auto& entry : fs::directory_iterator(figures_dir)) {
    const fs::path p = entry.path();
    if (p.extension() == ".png" && p.stem().string().rfind("quicklook_", 0) == 0 &&
        fs::exists(fs::path(p).replace_extension(".svg"))) {
      quick_looks.push_back(p.stem().string());
    }
  }
  std::sort(quick_looks.begin(), quick_looks.end());
  const fs::path page = figures_dir / "index.html";
  util::write_file_atomically(page, report_page(db, experiment, figures, quick_looks));
  result.written.push_back(page.string());
  result.missing = std::move(figures.missing);
  result.not_applicable = std::move(figures.not_applicable);
  return result;
}

}  // namespace gsx::report
