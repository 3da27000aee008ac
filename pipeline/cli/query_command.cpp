// `gsx query "SQL"`: read-only SQL on a workdir's database, as a table, CSV or JSON.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/query_output.hpp"
#include "exec/workdir.hpp"
#include "store/results_store.hpp"

namespace gsx::cli {

void add_query_command(CLI::App& app, int& exit_code) {
  auto* command = app.add_subcommand("query", "Run read-only SQL on the results database");
  struct Options {
    std::string sql;
    std::string workdir = "runs/quickstart";
    std::string format = "table";
  };
  auto options = std::make_shared<Options>();
  command->add_option("sql", options->sql, "SQL query (SELECT ...)")->required();
  command->add_option("--workdir,-w", options->workdir, "Workdir holding gsx.sqlite")
      ->capture_default_str();
  command->add_option("--format,-f", options->format, "table, csv or json")
      ->check(CLI::IsMember({"table", "csv", "json"}))
      ->capture_default_str();
  command->callback([options, &exit_code] {
    const exec::Workdir workdir{options->workdir};
    try {
      auto store = store::ResultsStore::open_read_only(workdir.database());
      store.database().execute("PRAGMA query_only = ON");
      auto statement = store.database().prepare(options->sql);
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
