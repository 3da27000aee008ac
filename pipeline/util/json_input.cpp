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

// Finds the first key given twice in one object, with its JSON pointer, reading the text as SAX
// events (the document itself is parsed afterwards; a syntax error is reported by that parse).
class RepeatedKeyFinder : public nlohmann::json_sax<nlohmann::json> {
 public:
  const std::string& repeated() const { return repeated_; }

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
    if (!frames_.back().keys.insert(name).second && repeated_.empty()) repeated_ = pointer();
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    return false;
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
    frames_.push_back(Frame{array, 0, 0, {}, {}});
    return true;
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
  std::string repeated_;
};

}  // namespace

nlohmann::json parse_user_json(std::string_view text) {
  check_depth(text);
  using nlohmann::json;
  RepeatedKeyFinder finder;
  json::sax_parse(text, &finder);
  if (!finder.repeated().empty()) {
    throw JsonInputError("the key is given twice in one object (only one value can hold)",
                         finder.repeated());
  }
  json document;
  try {
    document = json::parse(text);
  } catch (const json::parse_error& e) {
    throw JsonInputError(std::string("not valid JSON: ") + e.what());
  } catch (const json::out_of_range& e) {  // a number past a double's range, such as 1e999
    throw JsonInputError(std::string("a number is out of range (beyond about 1.8e308): ") +
                         e.what());
  }
  return document;
}

}  // namespace gsx::util
