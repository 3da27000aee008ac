#include "experiment/diagnostics.hpp"

#include "util/long_lines.hpp"

namespace gsx::experiment {

void Diagnostics::add(std::string path, std::string reason) {
  items_.push_back(
      {path.empty() ? "/" : util::with_long_lines_cut(path), util::with_long_lines_cut(reason)});
}

std::string Diagnostics::format(const std::string& source) const {
  std::string text;
  for (const auto& item : items_) text += source + ": " + item.path + ": " + item.reason + "\n";
  return text;
}

InvalidExperiment::InvalidExperiment(const std::string& source, Diagnostics diagnostics)
    : std::runtime_error(std::to_string(diagnostics.items().size()) + " problem(s) in " + source +
                         ":\n" + diagnostics.format(source)),
      diagnostics_(std::move(diagnostics)) {}

std::string pointer_append(const std::string& pointer, const std::string& segment) {
  std::string escaped;
  for (char c : segment) {
    if (c == '~') {
      escaped += "~0";
    } else if (c == '/') {
      escaped += "~1";
    } else {
      escaped += c;
    }
  }
  return pointer + "/" + escaped;
}

}  // namespace gsx::experiment
