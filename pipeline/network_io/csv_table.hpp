#pragma once
// A minimal reader for the comma-separated snapshot files: a header line of column names, then
// one record per line. Fields are trimmed of spaces and tabs; CRLF line ends and blank lines
// are accepted; quoting is not (snapshot files hold numbers only).
#include <cstddef>
#include <cstdint>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gsx::network_io {

class CsvTable {
 public:
  // Reads the header; throws InputError for an empty file or repeated column names.
  CsvTable(std::istream& in, std::string file);

  // Column index of `name`, if present.
  std::optional<std::size_t> column(std::string_view name) const;
  // Column index of `name`; InputError naming the header line if it is absent.
  std::size_t require_column(std::string_view name) const;

  // Next record; false at the end. A record with a different number of fields than the header
  // is an InputError.
  bool next();
  std::size_t line() const { return line_; }
  const std::string& file() const { return file_; }

  // Field of the current record as a particle id (decimal integer in [0, 2^32 - 2]) or a
  // finite number; InputError naming file, line and column otherwise.
  std::uint32_t id(std::size_t column) const;
  double number(std::size_t column) const;

 private:
  [[noreturn]] void fail(std::size_t column, const std::string& reason) const;

  std::istream& in_;
  std::string file_;
  std::vector<std::string> header_;
  std::vector<std::string> fields_;
  std::size_t line_ = 0;
};

}  // namespace gsx::network_io
