#pragma once
// Rows of a query and their three printed forms (`gsx query --format table|csv|json`).
#include <optional>
#include <string>
#include <vector>

#include "store/sqlite.hpp"

namespace gsx::cli {

struct QueryValue {
  enum class Type { null, integer, real, text } type = Type::null;
  std::int64_t integer = 0;
  double real = 0.0;
  std::string text;
  std::string to_string() const;  // reals with %.17g trimmed, so that nothing is lost
};

struct QueryResult {
  std::vector<std::string> columns;
  std::vector<std::vector<QueryValue>> rows;
};

QueryResult collect_rows(store::Statement& statement);
std::string format_table(const QueryResult& result);
std::string format_csv(const QueryResult& result);   // RFC 4180 quoting
std::string format_json(const QueryResult& result);  // an array of objects

}  // namespace gsx::cli
