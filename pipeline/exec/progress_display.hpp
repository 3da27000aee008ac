#pragma once
// How a run shows progress: on a terminal, one redrawn line with a bar, the running stages, their
// rate and ETA; otherwise a plain log line every `log_interval`.
#include <chrono>
#include <string>
#include <vector>

namespace gsx::exec {

struct RunningStageProgress {
  std::string name;       // e.g. "shear/2 of base"
  double fraction = 0.0;  // 0..1
  double elapsed_seconds = 0.0;
};

struct RunProgress {
  std::size_t done = 0;
  std::size_t total = 0;
  std::size_t failed = 0;
  std::vector<RunningStageProgress> running;
};

// Seconds left at the current rate, from a fraction done after `elapsed` seconds; negative when
// unknown (nothing done yet).
double eta_seconds(double fraction, double elapsed);
// "m:ss" or "h:mm:ss"; "?" when unknown, ">999 h" beyond (a rate near zero).
std::string format_duration(double seconds);
// `text` cut to `columns` characters (UTF-8 code points), ending in "..." when cut.
std::string fit_to_width(const std::string& text, std::size_t columns);
// Columns of the terminal on stderr (TIOCGWINSZ), else $COLUMNS, else 80.
std::size_t terminal_columns();

class ProgressDisplay {
 public:
  ProgressDisplay(bool terminal, std::chrono::seconds log_interval);
  ~ProgressDisplay();
  void update(const RunProgress& progress);
  // Clears the bar before a log line is written (terminal only).
  void clear();

 private:
  std::string line(const RunProgress& progress) const;
  bool terminal_;
  std::chrono::seconds log_interval_;
  std::chrono::steady_clock::time_point last_log_{};
  bool drawn_ = false;
};

}  // namespace gsx::exec
