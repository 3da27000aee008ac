#include "network_io/snapshot_files.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <unordered_map>

#include "network_io/csv_table.hpp"
#include "network_io/input_error.hpp"

namespace gsx::network_io {
namespace {

using ParticleIndex = network::ParticleId;

std::ifstream open(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open the file");
  return in;
}

void read_particles(const std::string& path, SnapshotFiles& files) {
  std::ifstream in = open(path);
  CsvTable table(in, path);
  const std::size_t id_column = table.require_column("id");
  const auto plate_column = table.column("plate");
  struct Row {
    std::uint32_t id;
    std::uint8_t plate;
    std::size_t line;
  };
  std::vector<Row> rows;
  while (table.next()) {
    std::uint8_t plate = 0;
    if (plate_column) {
      const std::uint32_t flag = table.id(*plate_column);
      if (flag > 1) throw InputError(path, table.line(), "column 'plate': must be 0 or 1");
      plate = static_cast<std::uint8_t>(flag);
    }
    rows.push_back({table.id(id_column), plate, table.line()});
  }
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.id < b.id; });
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (rows[k].id == rows[k - 1].id) {
      const auto [first, second] = std::minmax(rows[k].line, rows[k - 1].line);
      throw InputError(path, second,
                       "particle id " + std::to_string(rows[k].id) + " already listed on line " +
                           std::to_string(first));
    }
  }
  files.snapshot.particle_count = rows.size();
  bool any_plate = false;
  for (const Row& row : rows) {
    files.ids.push_back(row.id);
    files.snapshot.is_plate.push_back(row.plate);
    any_plate = any_plate || row.plate != 0;
  }
  if (!any_plate) files.snapshot.is_plate.clear();
}

void read_contacts(const std::string& path, const std::string& particles_name,
                   SnapshotFiles& files) {
  std::ifstream in = open(path);
  CsvTable table(in, path);
  const std::size_t ci = table.require_column("i");
  const std::size_t cj = table.require_column("j");
  constexpr std::array<const char*, 4> kForceColumns{"fn", "ft", "kn", "kt"};
  std::array<std::optional<std::size_t>, 4> force;
  std::size_t present = 0;
  for (std::size_t f = 0; f < 4; ++f) {
    force[f] = table.column(kForceColumns[f]);
    present += force[f] ? 1 : 0;
  }
  if (present != 0 && present != 4) {
    throw InputError(path, 1,
                     "columns fn, ft, kn, kt go together (potential energy needs all four)");
  }
  // Particle index of each file id.
  std::unordered_map<std::uint32_t, ParticleIndex> index;
  const bool dense = files.ids.empty() || files.ids.back() + 1 == files.ids.size();
  if (!dense) {
    for (std::size_t k = 0; k < files.ids.size(); ++k)
      index.emplace(files.ids[k], static_cast<ParticleIndex>(k));
  }
  const auto particle = [&](std::size_t column) {
    const std::uint32_t id = table.id(column);
    if (dense) {
      if (id >= files.ids.size()) {
        throw InputError(path, table.line(),
                         "column '" + std::string(column == ci ? "i" : "j") + "': particle " +
                             std::to_string(id) + " is not among the " +
                             std::to_string(files.ids.size()) + " particles of " + particles_name);
      }
      return static_cast<ParticleIndex>(id);
    }
    const auto it = index.find(id);
    if (it == index.end()) {
      throw InputError(path, table.line(),
                       "column '" + std::string(column == ci ? "i" : "j") + "': particle " +
                           std::to_string(id) + " is not in " + particles_name);
    }
    return it->second;
  };
  std::unordered_map<std::uint64_t, std::size_t> line_of_pair;
  network::Snapshot& snapshot = files.snapshot;
  while (table.next()) {
    const ParticleIndex a = particle(ci);
    const ParticleIndex b = particle(cj);
    if (a == b) {
      throw InputError(path, table.line(),
                       "particle " + std::to_string(files.ids[a]) + " in contact with itself");
    }
    const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
    const auto [it, inserted] = line_of_pair.emplace(key, table.line());
    if (!inserted) {
      throw InputError(path, table.line(),
                       "contact " + std::to_string(files.ids[a]) + "," +
                           std::to_string(files.ids[b]) + " already listed on line " +
                           std::to_string(it->second));
    }
    snapshot.contacts.push_back({a, b});
    if (present == 4) {
      network::ContactForce f{table.number(*force[0]), table.number(*force[1]),
                              table.number(*force[2]), table.number(*force[3])};
      if (!(f.kn > 0.0)) throw InputError(path, table.line(), "column 'kn': must be > 0");
      if (f.ft != 0.0 && !(f.kt > 0.0))
        throw InputError(path, table.line(), "column 'kt': must be > 0 where ft != 0");
      snapshot.forces.push_back(f);
    }
  }
}

}  // namespace

SnapshotFiles read_snapshot_files(const std::string& contacts_path,
                                  const std::optional<std::string>& particles_path,
                                  std::optional<std::size_t> node_count) {
  SnapshotFiles files;
  if (particles_path) {
    read_particles(*particles_path, files);
  } else {
    const std::size_t n = node_count.value_or(0);
    files.snapshot.particle_count = n;
    files.ids.resize(n);
    for (std::size_t k = 0; k < n; ++k) files.ids[k] = static_cast<std::uint32_t>(k);
  }
  read_contacts(contacts_path, particles_path ? *particles_path : "--nodes", files);
  return files;
}

}  // namespace gsx::network_io
