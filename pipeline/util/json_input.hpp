#pragma once
// JSON from the user (experiments, scenes): parsed with the checks nlohmann's parser leaves out.
// Nesting deeper than kMaxJsonDepth is refused before the document is built (destroying 100k
// nested arrays recurses and would overflow the stack), and so is a key given twice in one object
// (the parser would keep the last silently: a timestep given twice).
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace gsx::util {

inline constexpr int kMaxJsonDepth = 64;

// A document that is not valid JSON or fails a check above; what() says why, pointer() where: the
// JSON pointer of the value at fault (a repeated key, the value nested too deep, the number out of
// range, where the syntax broke); "/" when the text as a whole is at fault.
class JsonInputError : public std::runtime_error {
 public:
  explicit JsonInputError(const std::string& reason, std::string pointer = "/")
      : std::runtime_error(reason), pointer_(std::move(pointer)) {}
  const std::string& pointer() const { return pointer_; }

 private:
  std::string pointer_;
};

nlohmann::json parse_user_json(std::string_view text);

}  // namespace gsx::util
