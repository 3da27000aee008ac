#include "gsx_process.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "store/sqlite.hpp"

namespace gsx::testing {

pid_t start_process(const std::vector<std::string>& argv, const std::filesystem::path& output,
                    const std::map<std::string, std::string>& env) {
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    const int fd = ::open(output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    for (const auto& [name, value] : env) ::setenv(name.c_str(), value.c_str(), 1);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  return pid;
}

int wait_process(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + WTERMSIG(status);
}

ProcessResult run_process(const std::vector<std::string>& argv,
                          const std::map<std::string, std::string>& env) {
  const auto output = std::filesystem::temp_directory_path() /
                      ("gsx_process_" + std::to_string(::getpid()) + ".out");
  ProcessResult result;
  result.exit_code = wait_process(start_process(argv, output, env));
  std::ifstream in(output);
  std::stringstream text;
  text << in.rdbuf();
  result.output = text.str();
  std::filesystem::remove(output);
  return result;
}

std::string dump_results(const std::filesystem::path& database) {
  store::Database db(database, store::Database::Mode::read_only);
  std::string text;
  for (const char* sql :
       {"SELECT * FROM time_series ORDER BY stage_key, step",
        "SELECT * FROM network_measures ORDER BY stage_key, snapshot",
        "SELECT * FROM particle_snapshots ORDER BY stage_key, snapshot",
        "SELECT * FROM slip_events ORDER BY stage_key, event_index",
        "SELECT stage_key, path, sha256, bytes FROM artifacts ORDER BY stage_key, path"}) {
    auto s = db.prepare(sql);
    text += std::string(sql) + "\n";
    while (s.step()) {
      for (int c = 0; c < s.column_count(); ++c) {
        if (s.column_type(c) == 2) {
          char buffer[40];
          std::snprintf(buffer, sizeof buffer, "%.17g", s.column_double(c));
          text += buffer;
        } else {
          text += s.column_text(c);
        }
        text += c + 1 < s.column_count() ? "\t" : "\n";
      }
    }
  }
  return text;
}

std::int64_t count_rows(const std::filesystem::path& database, const std::string& sql) {
  store::Database db(database, store::Database::Mode::read_only);
  auto s = db.prepare(sql);
  s.step();
  return s.column_int(0);
}

}  // namespace gsx::testing
