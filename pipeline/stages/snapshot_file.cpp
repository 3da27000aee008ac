#include "stages/snapshot_file.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace gsx::stages {

std::string format_snapshot(const dem::LayerSnapshot& s) {
  std::size_t contacts = 0;
  for (const auto& c : s.contacts) contacts += c.j >= 0;
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "gsx-snapshot\t1\t{}\t{}\t{}\t{}\t{}\t{}\n", s.step,
                 s.time, s.shear_displacement, s.grain_count, s.position.size(), contacts);
  for (std::size_t p = 0; p < s.position.size(); ++p) {
    fmt::format_to(std::back_inserter(out), "{}\t{}\t{}\t{}\t{}\n", s.position[p].x(),
                   s.position[p].y(), s.position[p].z(), s.radius[p], s.body[p]);
  }
  for (const auto& c : s.contacts) {
    if (c.j < 0) continue;
    fmt::format_to(std::back_inserter(out), "{}\t{}\t{}\t{}\t{}\t{}\n", c.i, c.j, c.fn, c.ft, c.kn,
                   c.kt);
  }
  return fmt::to_string(out);
}

SnapshotData read_snapshot(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read snapshot " + path.string());
  std::string magic;
  int version = 0;
  std::size_t particles = 0, contacts = 0;
  SnapshotData data;
  in >> magic >> version >> data.step >> data.time >> data.shear_displacement >> data.grain_count >>
      particles >> contacts;
  if (!in || magic != "gsx-snapshot" || version != 1) {
    throw std::runtime_error(path.string() + " is not a gsx snapshot (version 1)");
  }
  data.position.resize(particles);
  data.radius.resize(particles);
  data.network.particle_count = particles;
  data.network.is_plate.resize(particles);
  for (std::size_t p = 0; p < particles; ++p) {
    int body = 0;
    in >> data.position[p][0] >> data.position[p][1] >> data.position[p][2] >> data.radius[p] >>
        body;
    data.network.is_plate[p] = body >= 0 ? 1 : 0;
  }
  data.network.contacts.resize(contacts);
  data.network.forces.resize(contacts);
  for (std::size_t c = 0; c < contacts; ++c) {
    auto& contact = data.network.contacts[c];
    auto& force = data.network.forces[c];
    in >> contact.i >> contact.j >> force.fn >> force.ft >> force.kn >> force.kt;
  }
  if (!in) throw std::runtime_error(path.string() + " is truncated");
  return data;
}

}  // namespace gsx::stages
