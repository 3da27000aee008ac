#include "util/json_input.hpp"

#include <fmt/format.h>

#include <set>
#include <string>
#include <vector>

namespace gsx::util {
namespace {

// The deepest nesting of arrays and objects, outside strings; throws past the limit.
void check_depth(std::string_view text) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        throw JsonInputError(
            fmt::format("nested deeper than {} levels (at byte {})", kMaxJsonDepth, i));
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

}  // namespace

nlohmann::json parse_user_json(std::string_view text) {
  check_depth(text);
  using nlohmann::json;
  std::vector<std::set<std::string>> keys;  // of each object being read
  std::string duplicate;
  const json::parser_callback_t callback = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
        keys.emplace_back();
        break;
      case json::parse_event_t::object_end:
        keys.pop_back();
        break;
      case json::parse_event_t::key:
        if (!keys.back().insert(parsed.get<std::string>()).second && duplicate.empty()) {
          duplicate = parsed.get<std::string>();
        }
        break;
      default:
        break;
    }
    return true;
  };
  json document;
  try {
    document = json::parse(text, callback);
  } catch (const json::parse_error& e) {
    throw JsonInputError(std::string("not valid JSON: ") + e.what());
  }
  if (!duplicate.empty()) {
    throw JsonInputError(fmt::format("the key \"{}\" is given twice in one object", duplicate));
  }
  return document;
}

}  // namespace gsx::util
