// The contact-file readers of `gsx network` on arbitrary bytes: a CONTACTS.csv with --nodes 64,
// or, when the input holds a NUL byte, PARTICLES.csv (before it) and CONTACTS.csv (after). They
// must give a snapshot or an InputError naming file and line.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "network_io/input_error.hpp"
#include "network_io/snapshot_files.hpp"

namespace {

// The files are written where the reader expects them: in a directory of this process's own.
const std::string& scratch() {
  static const std::string directory = [] {
    std::string pattern = "/tmp/gsx_contacts_fuzzer_XXXXXX";
    return std::string(::mkdtemp(pattern.data()));
  }();
  return directory;
}

std::string write(const std::string& name, const std::string& bytes) {
  const std::string path = scratch() + "/" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::size_t split = bytes.find('\0');
  try {
    if (split == std::string::npos) {
      gsx::network_io::read_snapshot_files(write("contacts.csv", bytes), std::nullopt, 64);
    } else {
      const std::string particles = write("particles.csv", bytes.substr(0, split));
      gsx::network_io::read_snapshot_files(write("contacts.csv", bytes.substr(split + 1)),
                                           particles, std::nullopt);
    }
  } catch (const gsx::network_io::InputError&) {
    // The answer to bad input.
  }
  return 0;
}
