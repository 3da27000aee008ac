#include "network_io/liggghts_dump.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

#include "gsx/dem/equivalent_properties.hpp"
#include "network_io/input_error.hpp"

namespace gsx::network_io {
namespace {

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

bool starts_with(const std::string& line, std::string_view prefix) {
  return line.rfind(prefix, 0) == 0;
}

// Reads a dump line by line, keeping the line number for messages.
class DumpReader {
 public:
  explicit DumpReader(const std::filesystem::path& path) : path_(path.string()), in_(path) {
    if (!in_) throw InputError(path_, 0, "cannot be read");
  }
  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++line_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  std::string expect(std::string_view what) {
    std::string line;
    if (!next(line)) fail(fmt::format("ends where {} was expected", what));
    return line;
  }
  [[noreturn]] void fail(const std::string& reason) const {
    throw InputError(path_, line_, reason);
  }
  const std::string& path() const { return path_; }
  std::size_t line() const { return line_; }

 private:
  std::string path_;
  std::ifstream in_;
  std::size_t line_ = 0;
};

double number(const std::string& word, const DumpReader& reader) {
  double v = 0;
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), v);
  if (error != std::errc() || end != word.data() + word.size() || !std::isfinite(v)) {
    reader.fail(fmt::format("\"{}\" is not a finite number", word));
  }
  return v;
}

// A value that must be a whole number in [0, limit] (an id, a type, a timestep, a count).
std::uint64_t whole(double v, double limit, const std::string& what, const std::string& file,
                    std::size_t line) {
  if (!(v >= 0 && v <= limit && v == std::floor(v))) {
    throw InputError(file, line,
                     fmt::format("{} {} is not a whole number in [0, {:g}]", what, v, limit));
  }
  return static_cast<std::uint64_t>(v);
}

// The number of values of each pair/gran/local keyword, in the order LIGGGHTS writes them; 0 for
// the history, whose length depends on the model. heatFlux's place is LIGGGHTS' source order (not
// measured: it needs a heat-transfer model).
constexpr std::array<std::pair<std::string_view, std::size_t>, 12> kPairGranLocalOrder{{
    {"pos", 6},
    {"vel", 6},
    {"id", 3},
    {"force", 3},
    {"force_normal", 3},
    {"force_tangential", 3},
    {"torque", 3},
    {"history", 0},
    {"contactArea", 1},
    {"delta", 1},
    {"contactPoint", 3},
    {"heatFlux", 1},
}};

std::array<double, 3> vector_at(const DumpFrame& f, std::size_t row, std::size_t column) {
  return {f.at(row, column), f.at(row, column + 1), f.at(row, column + 2)};
}

double norm(const std::array<double, 3>& v) {
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

}  // namespace

bool is_dump_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string first;
  return std::getline(in, first) && starts_with(first, "ITEM: TIMESTEP");
}

std::vector<DumpFrame> read_dump(const std::filesystem::path& path) {
  DumpReader reader(path);
  std::vector<DumpFrame> frames;
  std::string line;
  while (reader.next(line)) {
    if (line.empty()) continue;
    if (!starts_with(line, "ITEM: TIMESTEP")) reader.fail("expected \"ITEM: TIMESTEP\"");
    DumpFrame frame;
    frame.timestep_line = reader.line();
    const auto step = words(reader.expect("the timestep"));
    if (step.size() != 1) reader.fail("expected one timestep number");
    frame.timestep = whole(number(step[0], reader), 1e18, "timestep", reader.path(), reader.line());
    const std::string count_item = reader.expect("ITEM: NUMBER OF ATOMS or ENTRIES");
    if (count_item != "ITEM: NUMBER OF ATOMS" && count_item != "ITEM: NUMBER OF ENTRIES") {
      reader.fail("expected \"ITEM: NUMBER OF ATOMS\" or \"ITEM: NUMBER OF ENTRIES\"");
    }
    const double rows = number(reader.expect("the number of rows"), reader);
    if (rows < 0 || rows > 1e9 || rows != std::floor(rows)) reader.fail("not a row count");
    const auto box = words(reader.expect("ITEM: BOX BOUNDS"));
    if (box.size() < 3 || box[0] != "ITEM:" || box[1] != "BOX" || box[2] != "BOUNDS") {
      reader.fail("expected \"ITEM: BOX BOUNDS\"");
    }
    for (int a = 0; a < 3; ++a) {
      frame.periodic[a] = box.size() > 3 + static_cast<std::size_t>(a) && box[3 + a] == "pp";
      const auto bounds = words(reader.expect("the box bounds"));
      if (bounds.size() < 2) reader.fail("expected two box bounds");
      frame.bounds[a] = {number(bounds[0], reader), number(bounds[1], reader)};
      if (!(frame.bounds[a][0] < frame.bounds[a][1])) {
        reader.fail(
            fmt::format("box bounds {} {} along {}: the low bound must be below the high one",
                        bounds[0], bounds[1], "xyz"[a]));
      }
    }
    auto columns = words(reader.expect("ITEM: ATOMS or ITEM: ENTRIES"));
    if (columns.size() < 3 || columns[0] != "ITEM:" ||
        (columns[1] != "ATOMS" && columns[1] != "ENTRIES")) {
      reader.fail("expected \"ITEM: ATOMS\" or \"ITEM: ENTRIES\" and the column names");
    }
    frame.columns.assign(columns.begin() + 2, columns.end());
    frame.first_line = reader.line() + 1;
    for (std::size_t r = 0; r < static_cast<std::size_t>(rows); ++r) {
      const auto values = words(reader.expect("a row"));
      if (values.size() != frame.columns.size()) {
        reader.fail(fmt::format("{} values, the header names {} columns", values.size(),
                                frame.columns.size()));
      }
      for (const auto& v : values) frame.values.push_back(number(v, reader));
    }
    frames.push_back(std::move(frame));
  }
  if (frames.empty()) reader.fail("holds no timestep");
  return frames;
}

PairedFrames pair_frames_by_timestep(const std::vector<DumpFrame>& atoms,
                                     const std::string& atoms_file,
                                     const std::vector<DumpFrame>& contacts,
                                     const std::string& contacts_file) {
  PairedFrames paired;
  // Each file's first frame of every timestep, after refusing frames out of order.
  const auto first_frames = [&](const std::vector<DumpFrame>& frames, const std::string& file) {
    std::map<std::uint64_t, std::size_t> first;
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const auto& f = frames[k];
      if (k > 0 && f.timestep < frames[k - 1].timestep) {
        throw InputError(file, f.timestep_line,
                         fmt::format("timestep {} follows timestep {}: frames out of order",
                                     f.timestep, frames[k - 1].timestep));
      }
      if (!first.emplace(f.timestep, k).second) {
        paired.left_out.push_back(
            fmt::format("{} line {}: timestep {} repeated, its first frame kept", file,
                        f.timestep_line, f.timestep));
      }
    }
    return first;
  };
  const auto atoms_at = first_frames(atoms, atoms_file);
  const auto contacts_at = first_frames(contacts, contacts_file);
  const auto only_in = [&](const auto& here, const std::vector<DumpFrame>& frames,
                           const std::string& file, const auto& there, const std::string& other) {
    for (const auto& [step, k] : here) {
      if (!there.contains(step)) {
        paired.left_out.push_back(fmt::format("{} line {}: timestep {} is not in {}, left out",
                                              file, frames[k].timestep_line, step, other));
      }
    }
  };
  only_in(atoms_at, atoms, atoms_file, contacts_at, contacts_file);
  only_in(contacts_at, contacts, contacts_file, atoms_at, atoms_file);
  for (const auto& [step, a] : atoms_at) {
    const auto c = contacts_at.find(step);
    if (c != contacts_at.end()) paired.pairs.emplace_back(a, c->second);
  }
  return paired;
}

PairGranLocalColumns pair_gran_local_columns(const std::vector<std::string>& given_keywords,
                                             std::size_t column_count) {
  // A compute given no keyword writes these (measured: 25 columns for tangential history).
  const std::vector<std::string> keywords =
      given_keywords.empty() ? std::vector<std::string>{"pos",    "vel",     "id",         "force",
                                                        "torque", "history", "contactArea"}
                             : given_keywords;
  std::map<std::string_view, bool> given;
  for (const auto& k : keywords) {
    const auto known = std::find_if(kPairGranLocalOrder.begin(), kPairGranLocalOrder.end(),
                                    [&](const auto& e) { return e.first == k; });
    if (known == kPairGranLocalOrder.end()) {
      throw std::invalid_argument(
          fmt::format("\"{}\" is not a pair/gran/local keyword (pos vel id force force_normal "
                      "force_tangential torque history contactArea delta contactPoint heatFlux)",
                      k));
    }
    given[known->first] = true;
  }
  if (!given.contains("id")) {
    throw std::invalid_argument("the keywords have no \"id\": the contacts' atoms are unknown");
  }
  std::size_t fixed = 0;
  for (const auto& [name, count] : kPairGranLocalOrder) fixed += given.contains(name) ? count : 0;
  if (fixed > column_count || (!given.contains("history") && fixed != column_count)) {
    throw std::invalid_argument(fmt::format(
        "the keywords \"{}\" make {} columns{}, the dump has {}", fmt::join(keywords, " "), fixed,
        given.contains("history") ? " before the history" : "", column_count));
  }
  PairGranLocalColumns layout;
  layout.columns = column_count;
  std::size_t at = 0;
  for (const auto& [name, count] : kPairGranLocalOrder) {
    if (!given.contains(name)) continue;
    if (name == "pos") layout.position = at;
    if (name == "id") {
      layout.id1 = at;
      layout.id2 = at + 1;
    }
    if (name == "force") layout.force = at;
    if (name == "force_normal") layout.force_normal = at;
    if (name == "force_tangential") layout.force_tangential = at;
    if (name == "delta") layout.delta = at;
    at += name == "history" ? column_count - fixed : count;
  }
  return layout;
}

namespace {

// The words of the first command of a LIGGGHTS input script that `matches`, if any.
std::optional<std::vector<std::string>> first_command(
    const std::filesystem::path& input_script,
    const std::function<bool(const std::vector<std::string>&)>& matches) {
  std::ifstream in(input_script);
  if (!in) throw std::invalid_argument(input_script.string() + ": cannot be read");
  std::string line;
  std::string command;
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    // An & at the end of a line continues the command on the next.
    const auto last = line.find_last_not_of(" \t\r");
    if (last != std::string::npos && line[last] == '&') {
      command += line.substr(0, last) + " ";
      continue;
    }
    command += line;
    auto w = words(command);
    command.clear();
    if (matches(w)) return w;
  }
  return std::nullopt;
}

}  // namespace

std::vector<std::string> pair_gran_local_keywords(const std::filesystem::path& input_script) {
  const auto w = first_command(input_script, [](const std::vector<std::string>& words) {
    return words.size() >= 4 && words[0] == "compute" && words[3] == "pair/gran/local";
  });
  if (!w) {
    throw std::invalid_argument(input_script.string() +
                                ": no \"compute ID GROUP pair/gran/local ...\" command");
  }
  return {w->begin() + 4, w->end()};
}

double input_script_timestep(const std::filesystem::path& input_script) {
  const auto w = first_command(input_script, [](const std::vector<std::string>& words) {
    return !words.empty() && words[0] == "timestep";
  });
  if (!w) throw std::invalid_argument(input_script.string() + ": no \"timestep\" command");
  double dt = 0;
  const std::string& text = w->size() == 2 ? (*w)[1] : std::string();
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), dt);
  if (error != std::errc() || end != text.data() + text.size() || !(dt > 0) || !std::isfinite(dt)) {
    throw std::invalid_argument(fmt::format(
        "{}: \"timestep {}\" is not one number of seconds > 0 (a variable is not read; give "
        "--dt)",
        input_script.string(), text));
  }
  return dt;
}

SnapshotFiles liggghts_snapshot(const DumpFrame& atoms, const std::string& atoms_file,
                                const DumpFrame& contacts, const std::string& contacts_file,
                                const PairGranLocalColumns& layout,
                                const LiggghtsSnapshotOptions& options) {
  std::map<std::string, std::size_t> column;
  for (std::size_t c = 0; c < atoms.columns.size(); ++c) column[atoms.columns[c]] = c;
  for (const char* needed : {"id", "type", "x", "y", "z", "radius"}) {
    if (!column.contains(needed)) {
      throw InputError(atoms_file, atoms.first_line - 1,
                       fmt::format("timestep {}: no column \"{}\" (a dump custom with id type x y "
                                   "z radius at least)",
                                   atoms.timestep, needed));
    }
  }
  if (contacts.columns.size() != layout.columns) {
    throw InputError(contacts_file, contacts.first_line,
                     fmt::format("timestep {}: {} columns, the keywords make {}", contacts.timestep,
                                 contacts.columns.size(), layout.columns));
  }
  // Particle k is the k-th smallest id, as for CSV input.
  const std::size_t n = atoms.rows();
  std::vector<std::size_t> order(n);
  for (std::size_t r = 0; r < n; ++r) order[r] = r;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return atoms.at(a, column["id"]) < atoms.at(b, column["id"]);
  });
  SnapshotFiles files;
  files.snapshot.particle_count = n;
  files.snapshot.is_plate.resize(n);
  std::map<std::uint64_t, std::size_t> index_of_id;
  std::vector<std::array<double, 3>> position(n);
  std::vector<double> radius(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t r = order[k];
    const std::size_t line = atoms.first_line + r;
    const auto id = whole(atoms.at(r, column["id"]), 4294967295.0, "atom id", atoms_file, line);
    if (!index_of_id.emplace(id, k).second) {
      throw InputError(atoms_file, line,
                       fmt::format("timestep {}: atom id {} twice", atoms.timestep, id));
    }
    files.ids.push_back(static_cast<std::uint32_t>(id));
    const auto type =
        static_cast<int>(whole(atoms.at(r, column["type"]), 1e6, "atom type", atoms_file, line));
    files.snapshot.is_plate[k] = std::find(options.gouge_types.begin(), options.gouge_types.end(),
                                           type) == options.gouge_types.end();
    position[k] = {atoms.at(r, column["x"]), atoms.at(r, column["y"]), atoms.at(r, column["z"])};
    radius[k] = atoms.at(r, column["radius"]);
    if (!(radius[k] > 0)) {
      throw InputError(atoms_file, line,
                       fmt::format("atom {}: radius {} is not > 0", id, radius[k]));
    }
  }
  const bool stiffness = layout.delta.has_value() && options.material.has_value();
  // The normal and tangential parts given, or the whole force split along the centres' line.
  const bool forces = (layout.force_normal.has_value() && layout.force_tangential.has_value()) ||
                      layout.force.has_value();
  double youngs = 0;
  double shear = 0;
  if (stiffness) {
    youngs = dem::equivalent_youngs_modulus(*options.material, *options.material);
    shear = dem::equivalent_shear_modulus(*options.material, *options.material);
  }
  for (std::size_t c = 0; c < contacts.rows(); ++c) {
    // A pair listed with no overlap is not in contact (and would have no stiffness).
    if (layout.delta && !(contacts.at(c, *layout.delta) > 0)) continue;
    const std::size_t line = contacts.first_line + c;
    std::size_t ends[2];
    for (int e = 0; e < 2; ++e) {
      const auto id = whole(contacts.at(c, e == 0 ? layout.id1 : layout.id2), 4294967295.0,
                            "atom id", contacts_file, line);
      const auto it = index_of_id.find(id);
      if (it == index_of_id.end()) {
        throw InputError(contacts_file, line,
                         fmt::format("timestep {}: atom {}, which the atoms dump does not list",
                                     contacts.timestep, id));
      }
      ends[e] = it->second;
    }
    if (ends[0] == ends[1]) {
      throw InputError(contacts_file, line, "a contact of an atom with itself");
    }
    files.snapshot.contacts.push_back(
        {static_cast<network::ParticleId>(ends[0]), static_cast<network::ParticleId>(ends[1])});
    if (!stiffness || !forces) continue;
    network::ContactForce f;
    if (layout.force_normal && layout.force_tangential) {
      f.fn = norm(vector_at(contacts, c, *layout.force_normal));
      f.ft = layout.force_tangential ? norm(vector_at(contacts, c, *layout.force_tangential)) : 0.0;
    } else {
      // The normal from the centres, through the nearest periodic image.
      std::array<double, 3> d{};
      for (int a = 0; a < 3; ++a) {
        d[a] = position[ends[1]][a] - position[ends[0]][a];
        if (atoms.periodic[a]) {
          const double l = atoms.bounds[a][1] - atoms.bounds[a][0];
          d[a] -= l * std::nearbyint(d[a] / l);
        }
      }
      const double distance = norm(d);
      if (!(distance > 0)) {
        throw InputError(contacts_file, line, "the two atoms are at the same place");
      }
      const auto force = vector_at(contacts, c, *layout.force);
      const double along = (force[0] * d[0] + force[1] * d[1] + force[2] * d[2]) / distance;
      f.fn = std::abs(along);
      f.ft = std::sqrt(std::max(
          0.0, force[0] * force[0] + force[1] * force[1] + force[2] * force[2] - along * along));
    }
    const double overlap = contacts.at(c, *layout.delta);
    const double sqrt_rd =
        std::sqrt(dem::equivalent_radius(radius[ends[0]], radius[ends[1]]) * overlap);
    f.kn = (4.0 / 3.0) * youngs * sqrt_rd;  // eq. (5)
    f.kt = 8.0 * shear * sqrt_rd;           // eq. (6)
    files.snapshot.forces.push_back(f);
  }
  return files;
}

}  // namespace gsx::network_io
