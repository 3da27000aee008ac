#pragma once
// Suggestions for misspelt names: the closest candidate by edit distance, if it is close enough.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gsx::util {

std::size_t edit_distance(std::string_view a, std::string_view b);
// The candidate nearest to `word` when at most a third of its letters (and at least one) differ,
// else the shortest candidate that begins with `word`.
std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates);

}  // namespace gsx::util
