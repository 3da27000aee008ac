// `gsx query "SQL"` or `gsx query --file QUERY.sql`: read-only SQL on a workdir's database, as a
// table, CSV or JSON. `--param NAME=VALUE` binds :NAME (the queries in results_schema/queries/
// filter by :experiment and :run this way; a parameter left unbound is NULL, which they read as
// "all").
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "cli/commands.hpp"
#include "cli/query_output.hpp"
#include "exec/workdir.hpp"
#include "store/results_store.hpp"
#include "util/atomic_file.hpp"

namespace gsx::cli {
namespace {

std::string read_sql_file(const std::string& path) {
  try {
    return util::read_text_file(path);
  } catch (const std::runtime_error&) {
    throw UserError(fmt::format("--file {}: cannot be read", path), kBadInput);
  }
}

// Binds each NAME=VALUE to :NAME as text (SQLite compares it with a numeric column as a number).
void bind_parameters(store::Statement& statement, const std::vector<std::string>& parameters) {
  for (const std::string& parameter : parameters) {
    const auto equals = parameter.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw UserError(fmt::format("--param {}: expected NAME=VALUE", parameter), kBadInput);
    }
    const std::string name = ":" + parameter.substr(0, equals);
    const int index = statement.parameter_index(name);
    if (index == 0) {
      const std::vector<std::string> known = statement.parameter_names();
      const std::string has =
          known.empty() ? "it has none" : fmt::format("it has {}", fmt::join(known, ", "));
      throw UserError(
          fmt::format("--param {}: the query has no parameter {} ({})", parameter, name, has),
          kBadInput);
    }
    statement.bind(index, parameter.substr(equals + 1));
  }
}

}  // namespace

void add_query_command(CLI::App& app, int& exit_code) {
  auto* command = app.add_subcommand("query", "Run read-only SQL on the results database");
  struct Options {
    std::string sql;
    std::string file;
    std::vector<std::string> parameters;
    std::string workdir = "runs/quickstart";
    std::string format = "table";
  };
  auto options = std::make_shared<Options>();
  auto* sql = command->add_option("sql", options->sql, "SQL query (SELECT ...)");
  auto* file = command->add_option("--file", options->file,
                                   "Read the SQL from a file (e.g. results_schema/queries/*.sql)");
  sql->excludes(file);
  command->add_option("--param,-p", options->parameters,
                      "NAME=VALUE, bound to :NAME in the SQL (repeatable; unbound ones are NULL)");
  command->add_option("--workdir,-w", options->workdir, "Workdir holding gsx.sqlite")
      ->capture_default_str();
  command->add_option("--format,-f", options->format, "table, csv or json")
      ->check(CLI::IsMember({"table", "csv", "json"}))
      ->capture_default_str();
  command->callback([options, &exit_code] {
    if (options->sql.empty() && options->file.empty()) {
      throw UserError("give the SQL, or --file with a query file", kBadInput);
    }
    const std::string text = options->file.empty() ? options->sql : read_sql_file(options->file);
    const exec::Workdir workdir{options->workdir};
    try {
      auto store =
          store::ResultsStore::open_read_only(workdir.database(), !exec::workdir_in_use(workdir));
      store.database().execute("PRAGMA query_only = ON");
      auto statement = store.database().prepare_one_read_only(text);
      bind_parameters(statement, options->parameters);
      const QueryResult result = collect_rows(statement);
      fmt::print("{}", options->format == "csv"    ? format_csv(result)
                       : options->format == "json" ? format_json(result)
                                                   : format_table(result));
    } catch (const store::SqliteError& e) {
      throw UserError(e.what(), kBadInput);
    }
    exit_code = kOk;
  });
}

}  // namespace gsx::cli
