// `gsx report` on a small synthetic database (report/report_page.hpp): every figure kind is
// drawn; the SVGs parse as XML and the PNGs decode; the page references only files that exist;
// a second report re-draws nothing, a changed run re-draws its figures only; a figure whose data
// is missing is named with its run while the others are drawn.
#include <cairo.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "report/query_table.hpp"
#include "report/report_page.hpp"
#include "store/results_store.hpp"
#include "util/atomic_file.hpp"
#include "util/sha256.hpp"

namespace gsx::report {
namespace {

namespace fs = std::filesystem;

constexpr int kSamples = 240;   // time-series rows per run, every 0.1 ms
constexpr int kSnapshots = 48;  // network snapshots per run, every 0.5 ms
constexpr int kGrains = 24;

// mu of a sawtooth: a slip every 4 ms (sample 40 of each 40), falling 0.05 over 3 samples.
double mu_at(int i) {
  const int phase = i % 40;
  return phase < 37 ? 0.3 + 0.0015 * phase : 0.3555 - 0.0185 * (phase - 36);
}

class Report : public ::testing::Test {
 protected:
  void SetUp() override {
    root = fs::temp_directory_path() / ("gsx_report_test_" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root);
    auto store = store::ResultsStore::open_for_writing(root / "gsx.sqlite");
    store::Database& db = store.database();
    db.execute(
        "INSERT INTO experiments VALUES (1, 'synthetic', 'h', "
        "'{\"name\": \"synthetic\", \"description\": \"A synthetic aspect-ratio series "
        "<test>.\"}', "
        "'synthetic.json', '2026-01-01T00:00:00Z', '2026-01-01T00:00:00Z')");
    const char* samples[] = {"I", "II", "III", "IV"};
    for (int r = 1; r <= 4; ++r) add_run(db, r, samples[r - 1]);
  }
  void TearDown() override { fs::remove_all(root); }

  void add_run(store::Database& db, int r, const std::string& sample) {
    const double sigma = r == 1 ? 1e6 : 1e7;
    const double ly = 1e-3 * (0.5 + 0.5 * r), lx = 8e-3 / r;
    db.execute(fmt::format(
        "INSERT INTO runs VALUES ({0}, 1, '{1}', '{1}', 'constant_pressure', {2}, NULL, 0.01, "
        "{3}, 1, {4}, {5}, 0.8e-3, '{{\"shear\": {{\"drive_stiffness\": 0}}}}')",
        r, sample, sigma, kGrains, lx, ly));
    for (const char* kind : {"shear", "analyze", "events"}) {
      const std::string key = fmt::format("{}{}", kind, r);
      db.execute(
          fmt::format("INSERT INTO stages (stage_key, kind, params_json, physics_version, "
                      "threads, status) VALUES ('{}', '{}', '{{}}', 'p', 1, 'done')",
                      key, kind));
      const std::string role = std::string(kind) == "events" ? "events" : std::string(kind) + "/0";
      db.execute(fmt::format("INSERT INTO run_stages VALUES ({}, '{}', '{}')", r, role, key));
    }
    for (int i = 0; i < kSamples; ++i) {
      const double t = 1e-4 * i;
      db.execute(fmt::format(
          "INSERT INTO time_series (stage_key, step, time, shear_displacement, mu, normal_stress, "
          "shear_stress, thickness, porosity, z_mean, kinetic_energy, inertial_number) VALUES "
          "('shear{}', {}, {}, {}, {}, {}, 0, {}, {}, {}, 0, 1e-5)",
          r, i * 100, t, 0.1 * t, mu_at(i), sigma, 1.4e-3 + 1e-6 * std::sin(i), 0.4,
          4.0 + 0.1 * r));
    }
    const fs::path particles = root / "stages" / fmt::format("analyze{}", r) / "particles";
    fs::create_directories(particles);
    for (int k = 0; k < kSnapshots; ++k) {
      const double t = 5e-4 * k;
      db.execute(fmt::format(
          "INSERT INTO network_measures VALUES ('analyze{}', {}, {}, {}, {}, {}, 40, {}, 0.1, 0, "
          "0, 0, 4, 0.05, 1, {}, 10, 1e-9, '[[1e-4, 1], [1e-3, 0.5], [1e-2, 0.01]]', 0.9, 0.01, "
          "4.1, 20, 3.9, 4.2)",
          r, k, k * 500, t, 0.1 * t, kGrains, 4e-3 / r, kGrains));
      std::string rows = "particle\tx\ty\tz\tradius\tb\tz_contacts\tpe\n";
      for (int g = 0; g < kGrains; ++g) {
        rows += fmt::format("{}\t{}\t{}\t{}\t5e-5\t{}\t{}\t{}\n", g, 1e-4 * (g % 8), 1e-4 * (g / 8),
                            4e-4, 1e-4 * (1 + g), g % 6, 1e-10 * g);
      }
      util::write_file_atomically(particles / fmt::format("snapshot_{:06d}.tsv", k), rows);
      db.execute(
          fmt::format("INSERT INTO particle_snapshots VALUES ('analyze{}', {}, "
                      "'particles/snapshot_{:06d}.tsv', '{}', {})",
                      r, k, k, util::sha256_hex(rows), kGrains));
    }
    for (int e = 0; e < 5; ++e) {
      const double start = 1e-4 * (36 + 40 * e), end = start + 3e-4;
      db.execute(fmt::format(
          "INSERT INTO slip_events VALUES ('events{}', {}, {}, {}, 0.354, 0.3, 0.054, 1e-3, 2e-3, "
          "3e-4, -1e-6, -0.1, 1e-4, 5, 1, 'major')",
          r, e, start, end));
    }
    db.execute(
        fmt::format("INSERT INTO slip_statistics VALUES ('events{}', 5, 1, {}, 0.5, 0, {}, 0.33)",
                    r, 0.054 / r, sigma));
    // The claims statistics: a stacked profile of b-bar around the major slips, one ROC curve.
    for (int bin = 0; bin < 3; ++bin) {
      db.execute(fmt::format(
          "INSERT INTO epoch_profiles VALUES ('events{}', 'major', 'b_mean', 'normalised', {}, "
          "{}, {}, 0, 2e-5, 5)",
          r, bin, -0.5 + bin, 1e-5 * bin));
    }
    for (int point = 0; point < 3; ++point) {
      db.execute(fmt::format(
          "INSERT INTO precursor_roc VALUES ('events{}', 'b_detrended', 1e-4, {}, {}, {}, NULL)", r,
          point, 0.5 * point, std::min(1.0, 0.7 * point)));
    }
    db.execute(fmt::format(
        "INSERT INTO precursor_skill (stage_key, score, horizon, positives, negatives, auc, "
        "targets, warned) VALUES ('events{}', 'b_detrended', 1e-4, 10, 90, 0.6, 5, 2)",
        r));
  }

  ReportResult report() {
    auto store = store::ResultsStore::open_read_only(root / "gsx.sqlite");
    return write_report(store.database(), "synthetic", root, root / "figures", {});
  }

  fs::path root;
};

std::set<std::string> drawn(const ReportResult& r) {
  std::set<std::string> names;
  for (const auto& file : r.written) {
    const fs::path p(file);
    if (p.extension() == ".svg") names.insert(p.stem().string());
  }
  return names;
}

TEST_F(Report, DrawsEveryFigureKindAsSvgAndPngOnOnePage) {
  const ReportResult r = report();
  for (const auto& p : r.missing) ADD_FAILURE() << p.figure << ": " << p.message;
  const std::set<std::string> names = drawn(r);
  for (const char* figure : {"fig2ab_I", "fig2cd_I", "fig4_I", "fig5_I", "fig2ab_IV", "fig3",
                             "fig6", "fig7a", "fig7b", "slip_statistics", "epochs_I", "roc_I"}) {
    EXPECT_TRUE(names.contains(figure)) << figure;
  }
  // The SVGs are XML (Python's parser, as a browser would refuse them).
  std::string command =
      "python3 -c 'import sys, xml.dom.minidom\nfor f in sys.argv[1:]: "
      "xml.dom.minidom.parse(f)'";
  for (const auto& name : names) command += " " + (root / "figures" / (name + ".svg")).string();
  EXPECT_EQ(std::system(command.c_str()), 0);
  for (const auto& name : names) {
    const fs::path png = root / "figures" / (name + ".png");
    cairo_surface_t* image = cairo_image_surface_create_from_png(png.c_str());
    EXPECT_EQ(cairo_surface_status(image), CAIRO_STATUS_SUCCESS) << png;
    EXPECT_EQ(cairo_image_surface_get_width(image), 1008) << png;
    EXPECT_GT(cairo_image_surface_get_height(image), 200) << png;
    cairo_surface_destroy(image);
  }
  // The page references only files that exist.
  const std::string page = util::read_text_file(root / "figures" / "index.html");
  EXPECT_NE(page.find("A synthetic aspect-ratio series &lt;test&gt;."), std::string::npos);
  EXPECT_NE(page.find("fig7a_aspect_ratio_means.sql"), std::string::npos);
  int links = 0;
  for (const std::string attribute : {"src=\"", "href=\""}) {
    for (auto at = page.find(attribute); at != std::string::npos; at = page.find(attribute, at)) {
      at += attribute.size();
      const std::string target = page.substr(at, page.find('"', at) - at);
      if (target.rfind('#', 0) == 0) continue;
      ++links;
      EXPECT_TRUE(fs::exists(root / "figures" / target)) << target;
    }
  }
  EXPECT_GE(links, 3 * static_cast<int>(names.size()));
}

TEST_F(Report, RedrawsOnlyWhatChanged) {
  report();
  const ReportResult again = report();
  EXPECT_TRUE(drawn(again).empty());
  EXPECT_FALSE(again.unchanged.empty());
  {
    auto store = store::ResultsStore::open_for_writing(root / "gsx.sqlite");
    store.database().execute(
        "UPDATE time_series SET thickness = 1.5e-3 WHERE stage_key = 'shear2'");
  }
  const std::set<std::string> redrawn = drawn(report());
  EXPECT_TRUE(redrawn.contains("fig2ab_II"));
  EXPECT_FALSE(redrawn.contains("fig2ab_I"));
  EXPECT_FALSE(redrawn.contains("fig7a"));
}

TEST_F(Report, NamesTheRunWhoseDataIsMissingAndDrawsTheOthers) {
  fs::remove_all(root / "stages" / "analyze3" / "particles");
  const ReportResult r = report();
  ASSERT_FALSE(r.missing.empty());
  bool named = false;
  for (const auto& p : r.missing) {
    named = named || (p.figure == "fig5_III" && p.message.find("run III") != std::string::npos &&
                      p.message.find("particle file") != std::string::npos);
  }
  EXPECT_TRUE(named);
  const std::set<std::string> names = drawn(r);
  EXPECT_TRUE(names.contains("fig5_I"));
  EXPECT_TRUE(names.contains("fig2ab_III"));
}

// An experiment recorded again (its file edited, the stages shared) is read once: the claims
// queries take its newest recording, so that no stacked profile repeats its bins.
TEST_F(Report, AnExperimentRecordedAgainIsReadOnce) {
  const auto bins = [&] {
    auto store = store::ResultsStore::open_read_only(root / "gsx.sqlite");
    return run_query(store.database(),
                     query_file("claims_epoch_profiles.sql", {{"experiment", "synthetic"},
                                                              {"run", "I"},
                                                              {"signal", "b_mean"},
                                                              {"alignment", "normalised"}}))
        .rows();
  };
  const std::size_t once = bins();
  ASSERT_EQ(once, 3u);
  {
    auto store = store::ResultsStore::open_for_writing(root / "gsx.sqlite");
    store::Database& db = store.database();
    db.execute(
        "INSERT INTO experiments VALUES (2, 'synthetic', 'h2', '{\"name\": \"synthetic\"}', "
        "'synthetic.json', '2026-01-02T00:00:00Z', '2026-01-02T00:00:00Z')");
    db.execute(
        "INSERT INTO runs SELECT run_id + 4, 2, run_label, sample_label, protocol, "
        "confining_stress, normal_force, shear_velocity, n_particles, seed, lx, ly, lz, "
        "config_json FROM runs WHERE experiment_id = 1");
    db.execute(
        "INSERT INTO run_stages SELECT run_id + 4, role, stage_key FROM run_stages "
        "WHERE run_id <= 4");
  }
  EXPECT_EQ(bins(), once);
}

// A particle file cut at a row boundary still parses; its SHA-256 names it, and its figure alone
// is not drawn.
TEST_F(Report, AParticleFileCutShortFailsItsFigureAloneNamed) {
  for (const auto& entry : fs::directory_iterator(root / "stages" / "analyze2" / "particles")) {
    const std::string text = util::read_text_file(entry.path());
    util::write_file_atomically(entry.path(), text.substr(0, text.find('\n', text.size() / 2) + 1));
  }
  const ReportResult r = report();
  bool named = false;
  for (const auto& p : r.missing) {
    named = named || (p.figure == "fig5_II" && p.message.find("SHA-256") != std::string::npos);
  }
  EXPECT_TRUE(named);
  const std::set<std::string> names = drawn(r);
  EXPECT_FALSE(names.contains("fig5_II"));
  EXPECT_TRUE(names.contains("fig5_I"));
}

// A particle file cut mid-row, or with text where a number goes, fails its figure alone, named.
TEST_F(Report, AParticleFileThatCannotBeReadFailsItsFigureAloneNamed) {
  auto store = store::ResultsStore::open_for_writing(root / "gsx.sqlite");
  for (const auto& entry : fs::directory_iterator(root / "stages" / "analyze3" / "particles")) {
    std::string text = util::read_text_file(entry.path());
    text = text.substr(0, text.size() / 2) + "\tnan?\n";
    util::write_file_atomically(entry.path(), text);
    store.database().execute(fmt::format(
        "UPDATE particle_snapshots SET sha256 = '{}' WHERE stage_key = 'analyze3' AND path = "
        "'particles/{}'",
        util::sha256_hex(text), entry.path().filename().string()));
  }
  const ReportResult r = report();
  bool named = false;
  for (const auto& p : r.missing) {
    named =
        named || (p.figure == "fig5_III" && p.message.find("cannot be read") != std::string::npos);
  }
  EXPECT_TRUE(named);
  EXPECT_TRUE(drawn(r).contains("fig5_I"));
}

// A table one group of figures needs and the database lacks (an older or damaged database)
// fails that group, named; the others are drawn.
TEST_F(Report, ATableMissingFailsItsFiguresAloneNamed) {
  store::ResultsStore::open_for_writing(root / "gsx.sqlite")
      .database()
      .execute("DROP TABLE precursor_skill");
  const ReportResult r = report();
  bool named = false;
  for (const auto& p : r.missing) {
    named =
        named || (p.figure == "claims" && p.message.find("precursor_skill") != std::string::npos);
  }
  EXPECT_TRUE(named);
  EXPECT_TRUE(drawn(r).contains("fig5_I"));
  EXPECT_TRUE(drawn(r).contains("fig2ab_I"));
}

// Runs that differ in drive velocity (a velocity-step series) get the claims statistics against
// their inertial number; runs at one velocity do not.
TEST_F(Report, DrawsTheStatisticsAgainstTheDriveOnlyWhenTheRunsDifferInVelocity) {
  {
    auto store = store::ResultsStore::open_for_writing(root / "gsx.sqlite");
    for (int r = 1; r <= 4; ++r) {
      store.database().execute(fmt::format(
          "INSERT INTO epoch_statistics (stage_key, event_class, signal, events, scored, "
          "positive, fraction, fraction_lo, fraction_hi, null_scored, null_positive, "
          "null_fraction) VALUES ('events{}', 'major', 'b_mean', 5, 5, {}, {}, 0.2, 0.9, 20, 4, "
          "0.2)",
          r, r, 0.2 * r));
    }
  }
  const ReportResult same = report();
  EXPECT_FALSE(drawn(same).contains("drive_synthetic"));
  EXPECT_TRUE(std::any_of(same.not_applicable.begin(), same.not_applicable.end(),
                          [](const auto& p) { return p.figure == "drive_synthetic"; }));
  {
    auto store = store::ResultsStore::open_for_writing(root / "gsx.sqlite");
    store.database().execute("UPDATE runs SET shear_velocity = 0.01 / run_id");
  }
  const ReportResult steps = report();
  for (const auto& p : steps.missing) ADD_FAILURE() << p.figure << ": " << p.message;
  EXPECT_TRUE(drawn(steps).contains("drive_synthetic"));
}

}  // namespace
}  // namespace gsx::report
