#include "layer/configuration_paths.hpp"

#include <string>
#include <vector>

namespace gsx::layer {

namespace {

std::vector<std::string> split_dots(std::string_view path) {
  std::vector<std::string> names;
  std::size_t start = 0;
  for (std::size_t dot = path.find('.'); dot != std::string_view::npos;
       start = dot + 1, dot = path.find('.', start)) {
    names.emplace_back(path.substr(start, dot - start));
  }
  names.emplace_back(path.substr(start));
  return names;
}

}  // namespace

void pick_paths(const nlohmann::json& configuration, std::span<const std::string_view> paths,
                nlohmann::json& out) {
  for (const std::string_view path : paths) {
    const std::vector<std::string> names = split_dots(path);
    const nlohmann::json* from = &configuration;
    for (const std::string& name : names) {
      from = from->is_object() && from->contains(name) ? &(*from)[name] : nullptr;
      if (from == nullptr) break;
    }
    if (from == nullptr) continue;
    nlohmann::json* to = &out;
    for (const std::string& name : names) to = &(*to)[name];
    *to = *from;
  }
}

}  // namespace gsx::layer
