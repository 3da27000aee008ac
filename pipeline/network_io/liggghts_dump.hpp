#pragma once
// LIGGGHTS' own output as `gsx network` reads it (docs/formats.md):
//   a `dump custom` of the atoms: ITEM: blocks per timestep, columns named by ITEM: ATOMS (id,
//     type, x, y, z and radius at least), ids from 1;
//   a `dump local` of `compute pair/gran/local`: ITEM: ENTRIES names the columns only c_ID[k], so
//     their meaning follows the compute's keywords, which LIGGGHTS writes in a fixed order
//     whatever order they are given in (measured with Debian's LIGGGHTS 3.8.0): pos 6, vel 6,
//     id 3 (id1 id2 periodic-flag), force 3 (on id1), force_normal 3, force_tangential 3,
//     torque 3, history (the model's values), contactArea 1, delta 1, contactPoint 3, heatFlux 1.
// Several timesteps per file, space-separated. Every problem is an InputError naming the file,
// the line and the reason.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gsx/dem/material.hpp"
#include "network_io/snapshot_files.hpp"

namespace gsx::network_io {

// One timestep of a dump: its columns and rows (numbers, row-major).
struct DumpFrame {
  std::uint64_t timestep = 0;
  std::vector<std::string> columns;
  std::vector<double> values;  // rows × columns
  std::array<std::array<double, 2>, 3> bounds{};
  std::array<bool, 3> periodic{};  // from the BOX BOUNDS flags (pp)
  std::size_t timestep_line = 0;   // of its "ITEM: TIMESTEP" in the file, for messages
  std::size_t first_line = 0;      // of the first row in the file, for messages

  std::size_t rows() const { return columns.empty() ? 0 : values.size() / columns.size(); }
  double at(std::size_t row, std::size_t column) const {
    return values[row * columns.size() + column];
  }
};

// True when the file starts as a LIGGGHTS or LAMMPS dump does ("ITEM: TIMESTEP").
bool is_dump_file(const std::filesystem::path& path);

// Every timestep of a dump, in file order. Refuses box bounds whose low bound is not below the
// high one (as written high before low: the box would have a negative length).
std::vector<DumpFrame> read_dump(const std::filesystem::path& path);

// The frames of one run's two dumps (atoms and contacts) paired by timestep, in order, as indices.
// Frames out of order in either file (a timestep below the one before) are refused (InputError
// with the file and line). A timestep repeated in a file (a restarted run appending to its dumps)
// keeps its first frame, and a timestep in only one of the files is left out; each of those is
// named in `left_out`, for the caller to say.
struct PairedFrames {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;  // (atoms frame, contacts frame)
  std::vector<std::string> left_out;  // "file line N: timestep T ..." per frame not paired
};
PairedFrames pair_frames_by_timestep(const std::vector<DumpFrame>& atoms,
                                     const std::string& atoms_file,
                                     const std::vector<DumpFrame>& contacts,
                                     const std::string& contacts_file);

// Where the values of a pair/gran/local row are, from the compute's keywords.
struct PairGranLocalColumns {
  std::size_t columns = 0;  // in all
  std::size_t id1 = 0, id2 = 0;
  std::optional<std::size_t> position;          // x1 y1 z1 x2 y2 z2
  std::optional<std::size_t> force;             // fx fy fz on id1
  std::optional<std::size_t> force_normal;      // 3
  std::optional<std::size_t> force_tangential;  // 3
  std::optional<std::size_t> delta;             // the overlap
};

// The layout of `column_count` columns written for `keywords` ("id force delta"; none: LIGGGHTS'
// default, pos vel id force torque history contactArea). The history's length depends on the
// contact model, so it is whatever the others leave. Throws
// std::invalid_argument saying what does not fit (an unknown keyword, no id, the count).
PairGranLocalColumns pair_gran_local_columns(const std::vector<std::string>& keywords,
                                             std::size_t column_count);

// The keywords of the `compute ... pair/gran/local` of a LIGGGHTS input script (the first one),
// or std::invalid_argument when it has none.
std::vector<std::string> pair_gran_local_keywords(const std::filesystem::path& input_script);
// The `timestep` of a LIGGGHTS input script (the first one), in seconds (units si), or
// std::invalid_argument when it has none or it is not a plain number.
double input_script_timestep(const std::filesystem::path& input_script);

struct LiggghtsSnapshotOptions {
  std::vector<int> gouge_types;           // atom types that are nodes; others are plates, walls
  std::optional<dem::Material> material;  // for k_n, k_t (Hertz, eqs. 5-6) and so the PE
};

// One timestep as a network snapshot: the atoms of `atoms` (ids kept in `ids`), the contacts of
// `contacts`; fn and ft are the magnitudes of the force's normal and tangential parts (from
// force_normal/force_tangential, or from force and the line between the centres); k_n and k_t
// from delta, the radii and the material when both are known (else no forces: no PE). With
// delta, pairs listed without overlap are left out.
SnapshotFiles liggghts_snapshot(const DumpFrame& atoms, const std::string& atoms_file,
                                const DumpFrame& contacts, const std::string& contacts_file,
                                const PairGranLocalColumns& layout,
                                const LiggghtsSnapshotOptions& options);

}  // namespace gsx::network_io
