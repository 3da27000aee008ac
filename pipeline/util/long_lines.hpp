#pragma once
// Messages quote what the user gave; a value of megabytes (a 50 MB string where a protocol name
// goes) would be quoted whole. Lines past a length keep their start and end, with the count of
// characters left out between.
#include <cstddef>
#include <string>
#include <string_view>

namespace gsx::util {

inline constexpr std::size_t kMaxMessageLine = 500;

std::string with_long_lines_cut(std::string_view text, std::size_t max_line = kMaxMessageLine);

}  // namespace gsx::util
