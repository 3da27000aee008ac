#pragma once
// A malformed snapshot file: the message names the file, the line and the reason.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace gsx::network_io {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, std::size_t line, const std::string& reason)
      : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                           reason) {}
};

}  // namespace gsx::network_io
