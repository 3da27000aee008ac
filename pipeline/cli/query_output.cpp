#include "cli/query_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

namespace gsx::cli {

std::string QueryValue::to_string() const {
  switch (type) {
    case Type::null:
      return "";
    case Type::integer:
      return std::to_string(integer);
    case Type::real:
      return fmt::format("{}", real);  // shortest text that reads back as the same double
    case Type::text:
      return text;
  }
  return "";
}

QueryResult collect_rows(store::Statement& statement) {
  QueryResult result;
  for (int c = 0; c < statement.column_count(); ++c)
    result.columns.push_back(statement.column_name(c));
  while (statement.step()) {
    std::vector<QueryValue> row;
    for (int c = 0; c < statement.column_count(); ++c) {
      QueryValue v;
      switch (statement.column_type(c)) {
        case 1:
          v.type = QueryValue::Type::integer;
          v.integer = statement.column_int(c);
          break;
        case 2:
          v.type = QueryValue::Type::real;
          v.real = statement.column_double(c);
          break;
        case 5:
          break;
        default:
          v.type = QueryValue::Type::text;
          v.text = statement.column_text(c);
      }
      row.push_back(std::move(v));
    }
    result.rows.push_back(std::move(row));
  }
  return result;
}

std::string format_table(const QueryResult& result) {
  std::vector<std::size_t> widths;
  for (const auto& c : result.columns) widths.push_back(c.size());
  for (const auto& row : result.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      widths[c] = std::max(widths[c], row[c].to_string().size());
    }
  }
  std::string text;
  auto add_row = [&](const std::vector<std::string>& cells) {
    for (std::size_t c = 0; c < cells.size(); ++c) {
      text += fmt::format("{}{:<{}}", c ? "  " : "", cells[c], widths[c]);
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    text += "\n";
  };
  add_row(result.columns);
  std::vector<std::string> rule;
  for (auto w : widths) rule.push_back(std::string(w, '-'));
  add_row(rule);
  for (const auto& row : result.rows) {
    std::vector<std::string> cells;
    for (const auto& v : row) cells.push_back(v.to_string());
    add_row(cells);
  }
  return text + fmt::format("({} row{})\n", result.rows.size(), result.rows.size() == 1 ? "" : "s");
}

std::string format_csv(const QueryResult& result) {
  auto quote = [](const std::string& cell) {
    if (cell.find_first_of(",\"\n\r") == std::string::npos) return cell;
    std::string quoted = "\"";
    for (char ch : cell) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return quoted + "\"";
  };
  std::string text;
  for (std::size_t c = 0; c < result.columns.size(); ++c) {
    text += (c ? "," : "") + quote(result.columns[c]);
  }
  text += "\n";
  for (const auto& row : result.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) text += (c ? "," : "") + quote(row[c].to_string());
    text += "\n";
  }
  return text;
}

std::string format_json(const QueryResult& result) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const auto& row : result.rows) {
    nlohmann::ordered_json object = nlohmann::ordered_json::object();
    for (std::size_t c = 0; c < row.size(); ++c) {
      const auto& v = row[c];
      switch (v.type) {
        case QueryValue::Type::null:
          object[result.columns[c]] = nullptr;
          break;
        case QueryValue::Type::integer:
          object[result.columns[c]] = v.integer;
          break;
        case QueryValue::Type::real:
          object[result.columns[c]] = v.real;
          break;
        case QueryValue::Type::text:
          object[result.columns[c]] = v.text;
      }
    }
    rows.push_back(std::move(object));
  }
  return rows.dump(2) + "\n";
}

}  // namespace gsx::cli
