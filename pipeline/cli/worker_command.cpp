// `gsx worker --stage DIR` (hidden): runs one stage; what every executor starts.
#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "exec/worker.hpp"
#include "stages/physics_version.hpp"

namespace gsx::cli {

void add_worker_command(CLI::App& app, int& exit_code) {
  auto* command = app.add_subcommand("worker", "Run one stage (started by gsx run)");
  command->group("");  // hidden from the help of gsx
  auto stage_dir = std::make_shared<std::string>();
  command->add_option("--stage", *stage_dir, "Stage directory holding stage.json")
      ->required()
      ->check(CLI::ExistingDirectory);
  command->callback([stage_dir, &exit_code] {
    set_up_logging();
    exit_code = exec::run_worker(*stage_dir, stages::stage_kinds(), stages::physics_version(),
                                 joined_command_line());
  });
}

}  // namespace gsx::cli
