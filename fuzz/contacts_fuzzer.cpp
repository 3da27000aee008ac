// The contact-file readers of `gsx network` on arbitrary bytes: a CONTACTS.csv with --nodes 64,
// or, when the input holds a NUL byte, PARTICLES.csv (before it) and CONTACTS.csv (after); input
// that starts as a dump ("ITEM:") is LIGGGHTS' atoms dump and pair/gran/local dump ("id force
// delta") around the NUL instead. They must give a snapshot or an InputError naming file and line
// (or, for keywords that do not fit the columns, std::invalid_argument).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "network_io/input_error.hpp"
#include "network_io/liggghts_dump.hpp"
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

void read_liggghts(const std::string& atoms_bytes, const std::string& contacts_bytes) {
  using namespace gsx::network_io;
  const std::string atoms_file = write("atoms.dump", atoms_bytes);
  const std::string contacts_file = write("contacts.dump", contacts_bytes);
  const auto atoms = read_dump(atoms_file);
  const auto contacts = read_dump(contacts_file);
  const auto layout = pair_gran_local_columns({"id", "force", "delta"}, contacts[0].columns.size());
  const LiggghtsSnapshotOptions options{{1}, gsx::dem::Material{1e8, 0.25, 2900}};
  for (const auto& c : contacts) {
    for (const auto& a : atoms) {
      if (a.timestep == c.timestep)
        liggghts_snapshot(a, atoms_file, c, contacts_file, layout, options);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::size_t split = bytes.find('\0');
  try {
    if (bytes.rfind("ITEM:", 0) == 0 && split != std::string::npos) {
      read_liggghts(bytes.substr(0, split), bytes.substr(split + 1));
    } else if (split == std::string::npos) {
      gsx::network_io::read_snapshot_files(write("contacts.csv", bytes), std::nullopt, 64);
    } else {
      const std::string particles = write("particles.csv", bytes.substr(0, split));
      gsx::network_io::read_snapshot_files(write("contacts.csv", bytes.substr(split + 1)),
                                           particles, std::nullopt);
    }
  } catch (const gsx::network_io::InputError&) {
    // The answer to bad input.
  } catch (const std::invalid_argument&) {
    // Keywords that do not fit the dump's columns.
  }
  return 0;
}
