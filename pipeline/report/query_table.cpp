#include "report/query_table.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "util/embedded_text.hpp"

namespace gsx::report {

FigureQuery query_file(const std::string& file, std::map<std::string, std::string> params) {
  for (const auto& q : embedded::result_queries()) {
    if (q.name == file) return {file, std::string(q.text), std::move(params)};
  }
  throw std::logic_error("no query file " + file + " in results_schema/queries");
}

const std::vector<double>& QueryTable::numbers(const std::string& column) const {
  const auto it = numbers_.find(column);
  if (it == numbers_.end()) throw std::out_of_range("the query has no column " + column);
  return it->second;
}

const std::vector<std::string>& QueryTable::texts(const std::string& column) const {
  const auto it = texts_.find(column);
  if (it == texts_.end()) throw std::out_of_range("the query has no column " + column);
  return it->second;
}

QueryTable run_query(store::Database& db, const FigureQuery& query) {
  store::Statement statement = db.prepare(query.sql);
  for (const std::string& name : statement.parameter_names()) {
    const int index = statement.parameter_index(name);
    const auto it = query.params.find(name.substr(1));
    if (it == query.params.end()) {
      statement.bind_null(index);
      continue;
    }
    double number = 0;
    const std::string& v = it->second;
    const auto [end, error] = std::from_chars(v.data(), v.data() + v.size(), number);
    if (error == std::errc() && end == v.data() + v.size()) {
      statement.bind(index, number);
    } else {
      statement.bind(index, v);
    }
  }
  QueryTable table;
  std::vector<std::string> columns;
  for (int c = 0; c < statement.column_count(); ++c) {
    columns.push_back(statement.column_name(c));
    table.numbers_[columns.back()];
    table.texts_[columns.back()];
  }
  while (statement.step()) {
    for (int c = 0; c < statement.column_count(); ++c) {
      const bool null = statement.is_null(c);
      const int type = statement.column_type(c);
      table.numbers_[columns[c]].push_back(
          null || type > 2 ? std::numeric_limits<double>::quiet_NaN() : statement.column_double(c));
      table.texts_[columns[c]].push_back(null ? std::string() : statement.column_text(c));
    }
    ++table.rows_;
  }
  return table;
}

}  // namespace gsx::report
