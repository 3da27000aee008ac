#include "util/long_lines.hpp"

#include <fmt/format.h>

namespace gsx::util {

std::string with_long_lines_cut(std::string_view text, std::size_t max_line) {
  const std::size_t keep_end = max_line / 5;
  const std::size_t keep_start = max_line - keep_end;
  std::string out;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    if (line.size() <= max_line) {
      out += line;
    } else {
      out += line.substr(0, keep_start);
      out += fmt::format(" [... {} characters left out ...] ", line.size() - keep_start - keep_end);
      out += line.substr(line.size() - keep_end);
    }
    if (end == std::string_view::npos) break;
    out += '\n';
    text.remove_prefix(end + 1);
  }
  return out;
}

}  // namespace gsx::util
