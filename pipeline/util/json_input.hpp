#pragma once
// JSON from the user (experiments, scenes): parsed with the checks nlohmann's parser leaves out.
// Nesting deeper than kMaxJsonDepth is refused before parsing (the parser recurses and would
// overflow the stack on 100k nested arrays), and so is a key given twice in one object (the
// parser would keep the last silently: a timestep given twice).
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>

namespace gsx::util {

inline constexpr int kMaxJsonDepth = 64;

// A document that is not valid JSON or fails a check above; what() says where and why.
class JsonInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

nlohmann::json parse_user_json(std::string_view text);

}  // namespace gsx::util
