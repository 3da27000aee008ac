#include "util/json_input.hpp"

#include <fmt/format.h>

#include <set>
#include <string>
#include <vector>

namespace gsx::util {
namespace {

// Reads the text as SAX events (nlohmann's SAX parser keeps its own stack: it does not recurse)
// and stops at the first problem, with the JSON pointer of the value at fault: nesting past the
// limit, a key given twice in one object, a syntax error, a number beyond a double's range. The
// document itself is parsed afterwards, once none was found.
class UserJsonChecker : public nlohmann::json_sax<nlohmann::json> {
 public:
  bool found() const { return !reason_.empty(); }
  const std::string& reason() const { return reason_; }
  const std::string& where() const { return where_; }

  bool null() override { return element(); }
  bool boolean(bool) override { return element(); }
  bool number_integer(number_integer_t) override { return element(); }
  bool number_unsigned(number_unsigned_t) override { return element(); }
  bool number_float(number_float_t, const string_t&) override { return element(); }
  bool string(string_t&) override { return element(); }
  bool binary(binary_t&) override { return element(); }
  bool start_object(std::size_t) override { return open(false); }
  bool start_array(std::size_t) override { return open(true); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& name) override {
    frames_.back().key = name;
    if (!frames_.back().keys.insert(name).second) {
      return stop("the key is given twice in one object (only one value can hold)", pointer());
    }
    return true;
  }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& e) override {
    // The value being read when the parser stopped: in an array, the one after the last begun.
    if (!frames_.empty() && frames_.back().array) frames_.back().index = frames_.back().count;
    const bool overflow = dynamic_cast<const nlohmann::json::out_of_range*>(&e) != nullptr;
    return stop(
        overflow ? fmt::format("a number is out of range (beyond about 1.8e308; byte {})", position)
                 : std::string("not valid JSON: ") + e.what(),
        pointer());
  }

 private:
  struct Frame {
    bool array = false;
    std::size_t index = 0;  // of the element being read, in an array
    std::size_t count = 0;  // elements begun, in an array
    std::string key;        // being read, in an object
    std::set<std::string> keys;
  };
  bool element() {
    if (!frames_.empty() && frames_.back().array) frames_.back().index = frames_.back().count++;
    return true;
  }
  bool open(bool array) {
    element();
    if (static_cast<int>(frames_.size()) >= kMaxJsonDepth) {
      return stop(fmt::format("nested deeper than {} levels", kMaxJsonDepth), pointer());
    }
    frames_.push_back(Frame{array, 0, 0, {}, {}});
    return true;
  }
  bool stop(std::string reason, std::string where) {
    reason_ = std::move(reason);
    where_ = where.empty() ? "/" : std::move(where);
    return false;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }
  // RFC 6901: "~" is written "~0" and "/" is written "~1".
  std::string pointer() const {
    std::string text;
    for (const Frame& frame : frames_) {
      text += '/';
      if (frame.array) {
        text += std::to_string(frame.index);
        continue;
      }
      for (const char c : frame.key) text += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
    }
    return text;
  }
  std::vector<Frame> frames_;
  std::string reason_;
  std::string where_;
};

}  // namespace

nlohmann::json parse_user_json(std::string_view text) {
  UserJsonChecker checker;
  nlohmann::json::sax_parse(text, &checker);
  if (checker.found()) throw JsonInputError(checker.reason(), checker.where());
  return nlohmann::json::parse(text);
}

}  // namespace gsx::util
