#include "exec/progress_display.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>

namespace gsx::exec {

double eta_seconds(double fraction, double elapsed) {
  if (fraction <= 0.0 || elapsed <= 0.0) return -1.0;
  return elapsed * (1.0 - fraction) / fraction;
}

std::string format_duration(double seconds) {
  if (seconds < 0) return "?";
  const auto s = static_cast<long>(std::lround(seconds));
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60);
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

ProgressDisplay::ProgressDisplay(bool terminal, std::chrono::seconds log_interval)
    : terminal_(terminal), log_interval_(log_interval) {}

ProgressDisplay::~ProgressDisplay() {
  clear();
}

std::string ProgressDisplay::line(const RunProgress& progress) const {
  std::string text = fmt::format("{}/{} stages done", progress.done, progress.total);
  if (progress.failed > 0) text += fmt::format(", {} failed", progress.failed);
  for (const auto& stage : progress.running) {
    const double rate =
        stage.elapsed_seconds > 0 ? 100.0 * stage.fraction / stage.elapsed_seconds : 0.0;
    text += fmt::format(" | {} {:.0f}% ({:.2f} %/s, ETA {})", stage.name, 100.0 * stage.fraction,
                        rate, format_duration(eta_seconds(stage.fraction, stage.elapsed_seconds)));
  }
  return text;
}

void ProgressDisplay::update(const RunProgress& progress) {
  if (!terminal_) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_log_ < log_interval_) return;
    last_log_ = now;
    spdlog::info("progress: {}", line(progress));
    return;
  }
  constexpr int kWidth = 24;
  const double fraction =
      progress.total ? static_cast<double>(progress.done) / static_cast<double>(progress.total)
                     : 1.0;
  const int filled = static_cast<int>(fraction * kWidth);
  const std::string bar = std::string(static_cast<std::size_t>(filled), '#') +
                          std::string(static_cast<std::size_t>(kWidth - filled), '.');
  std::string text = fmt::format("[{}] {}", bar, line(progress));
  if (text.size() > 200) text = text.substr(0, 197) + "...";
  std::fprintf(stderr, "\r\033[K%s", text.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressDisplay::clear() {
  if (!terminal_ || !drawn_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace gsx::exec
