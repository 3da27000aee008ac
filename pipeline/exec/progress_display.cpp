#include "exec/progress_display.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace gsx::exec {

double eta_seconds(double fraction, double elapsed) {
  if (fraction <= 0.0 || elapsed <= 0.0) return -1.0;
  return elapsed * (1.0 - fraction) / fraction;
}

std::string format_duration(double seconds) {
  if (!(seconds >= 0)) return "?";
  constexpr double kLongest = 999.0 * 3600.0;
  if (seconds > kLongest) return ">999 h";
  const auto s = static_cast<long>(std::lround(seconds));
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60);
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

std::string fit_to_width(const std::string& text, std::size_t columns) {
  const auto is_continuation = [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
  };
  std::size_t characters = 0;
  for (const char c : text) characters += is_continuation(c) ? 0 : 1;
  if (characters <= columns) return text;
  const std::size_t keep = columns > 3 ? columns - 3 : 0;
  std::size_t end = 0;
  for (std::size_t kept = 0; end < text.size(); ++end) {
    if (!is_continuation(text[end]) && kept++ == keep) break;
  }
  return text.substr(0, end) + std::string("...").substr(0, columns - keep);
}

std::size_t terminal_columns() {
  struct winsize size {};
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0) return size.ws_col;
  if (const char* columns = std::getenv("COLUMNS")) {
    const long parsed = std::strtol(columns, nullptr, 10);
    if (parsed > 0 && parsed < 10000) return static_cast<std::size_t>(parsed);
  }
  return 80;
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
  // One column short of the width: a line that fills it wraps on some terminals, and \r would
  // then redraw only its second half.
  const std::string text =
      fit_to_width(fmt::format("[{}] {}", bar, line(progress)), terminal_columns() - 1);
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
