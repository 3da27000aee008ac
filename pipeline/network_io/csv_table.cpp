#include "network_io/csv_table.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "network_io/input_error.hpp"

namespace gsx::network_io {
namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string> split(std::string_view line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    fields.emplace_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

}  // namespace

CsvTable::CsvTable(std::istream& in, std::string file) : in_(in), file_(std::move(file)) {
  std::string text;
  while (std::getline(in_, text)) {
    ++line_;
    if (!trim(text).empty()) break;
  }
  if (trim(text).empty()) throw InputError(file_, 0, "empty file: expected a header line");
  header_ = split(text);
  for (std::size_t c = 0; c < header_.size(); ++c) {
    if (header_[c].empty()) throw InputError(file_, line_, "empty column name in the header");
    for (std::size_t d = 0; d < c; ++d) {
      if (header_[d] == header_[c])
        throw InputError(file_, line_, "column '" + header_[c] + "' appears twice in the header");
    }
  }
}

std::optional<std::size_t> CsvTable::column(std::string_view name) const {
  for (std::size_t c = 0; c < header_.size(); ++c)
    if (header_[c] == name) return c;
  return std::nullopt;
}

std::size_t CsvTable::require_column(std::string_view name) const {
  if (const auto c = column(name)) return *c;
  throw InputError(file_, 1, "the header has no column '" + std::string(name) + "'");
}

bool CsvTable::next() {
  std::string text;
  while (std::getline(in_, text)) {
    ++line_;
    if (trim(text).empty()) continue;
    fields_ = split(text);
    if (fields_.size() != header_.size()) {
      throw InputError(file_, line_,
                       std::to_string(fields_.size()) + " fields, the header has " +
                           std::to_string(header_.size()));
    }
    return true;
  }
  return false;
}

void CsvTable::fail(std::size_t column, const std::string& reason) const {
  throw InputError(file_, line_, "column '" + header_[column] + "': " + reason);
}

std::uint32_t CsvTable::id(std::size_t column) const {
  const std::string& text = fields_[column];
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    fail(column, "'" + text + "' is not a non-negative integer id");
  if (value >= std::numeric_limits<std::uint32_t>::max())
    fail(column, "id " + text + " is too large");
  return static_cast<std::uint32_t>(value);
}

double CsvTable::number(std::size_t column) const {
  const std::string& text = fields_[column];
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() ||
      !std::isfinite(value))
    fail(column, "'" + text + "' is not a finite number");
  return value;
}

}  // namespace gsx::network_io
