#pragma once
// Tab-separated tables, the format stages hand rows to the store in: a header of column names,
// then one line per row. Numbers are written in the shortest form that reads back as the same
// double, so results survive the round trip bit for bit.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace gsx::util {

std::string tsv_number(double value);
std::string tsv_line(const std::vector<std::string>& fields);

// A whole table read into memory: columns by name, each a vector of the same length.
struct TsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const;  // throws std::runtime_error if absent
  std::vector<double> numbers(const std::string& name) const;
  // As numbers, with NaN for an empty field (a value a row does not have).
  std::vector<double> numbers_or_nan(const std::string& name) const;
};

TsvTable read_tsv(const std::filesystem::path& path);

}  // namespace gsx::util
