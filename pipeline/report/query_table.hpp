#pragma once
// A query's result as columns, for the figures: every figure is drawn from one or more SQL
// queries (the files of results_schema/queries, or a statement of its own), shown beside it on
// the report's page.
#include <map>
#include <string>
#include <vector>

#include "store/sqlite.hpp"

namespace gsx::report {

// A query and its parameters (:name = value; a value that reads as a number is bound as one).
struct FigureQuery {
  std::string name;  // the query file's name, or what the statement selects
  std::string sql;
  std::map<std::string, std::string> params;
};

// The text of results_schema/queries/<file>, compiled into the binary.
FigureQuery query_file(const std::string& file, std::map<std::string, std::string> params);

class QueryTable {
 public:
  std::size_t rows() const { return rows_; }
  // A column's values: NaN (numbers) or "" (texts) where NULL. Throws std::out_of_range naming
  // the column when the query has none of that name.
  const std::vector<double>& numbers(const std::string& column) const;
  const std::vector<std::string>& texts(const std::string& column) const;

 private:
  friend QueryTable run_query(store::Database& db, const FigureQuery& query);
  std::size_t rows_ = 0;
  std::map<std::string, std::vector<double>> numbers_;
  std::map<std::string, std::vector<std::string>> texts_;
};

// Parameters the query names but `query.params` does not give are bound to NULL (every one).
QueryTable run_query(store::Database& db, const FigureQuery& query);

}  // namespace gsx::report
