#include "layer/snapshot_file.hpp"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

namespace gsx::layer {

constexpr int kSnapshotVersion = 2;

std::string format_snapshot(const dem::LayerSnapshot& s) {
  std::size_t contacts = 0;
  for (const auto& c : s.contacts) contacts += c.j >= 0;
  fmt::memory_buffer out;
  auto line = std::back_inserter(out);
  fmt::format_to(line, "gsx-snapshot\t{}\t{}\t{}\t{}\t{}\t{}\t{}\n", kSnapshotVersion, s.step,
                 s.time, s.shear_displacement, s.grain_count, s.position.size(), contacts);
  for (std::size_t p = 0; p < s.position.size(); ++p) {
    const dem::Vec3& x = s.position[p];
    const dem::Vec3& v = s.velocity[p];
    const dem::Vec3& w = s.angular_velocity[p];
    fmt::format_to(line, "{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\n", x.x(), x.y(), x.z(),
                   s.radius[p], s.body[p], v.x(), v.y(), v.z(), w.x(), w.y(), w.z());
  }
  for (const auto& c : s.contacts) {
    if (c.j < 0) continue;
    fmt::format_to(line, "{}\t{}\t{}\t{}\t{}\t{}\t{}\n", c.i, c.j, c.overlap, c.fn, c.ft, c.kn,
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
  if (!in || magic != "gsx-snapshot" || (version != 1 && version != 2)) {
    throw std::runtime_error(path.string() + " is not a gsx snapshot (versions 1 and 2)");
  }
  if (data.grain_count > particles) {
    throw std::runtime_error(path.string() + ": more gouge grains than particles in its header");
  }
  data.position.resize(particles);
  data.radius.resize(particles);
  data.body.resize(particles);
  data.velocity.assign(particles, {0, 0, 0});
  data.angular_velocity.assign(particles, {0, 0, 0});
  data.network.particle_count = particles;
  data.network.is_plate.resize(particles);
  for (std::size_t p = 0; p < particles; ++p) {
    int& body = data.body[p];
    in >> data.position[p][0] >> data.position[p][1] >> data.position[p][2] >> data.radius[p] >>
        body;
    if (version >= 2) {
      in >> data.velocity[p][0] >> data.velocity[p][1] >> data.velocity[p][2] >>
          data.angular_velocity[p][0] >> data.angular_velocity[p][1] >> data.angular_velocity[p][2];
    }
    data.network.is_plate[p] = body >= 0 ? 1 : 0;
  }
  data.network.contacts.resize(contacts);
  data.network.forces.resize(contacts);
  data.overlap.assign(contacts, 0.0);
  for (std::size_t c = 0; c < contacts; ++c) {
    auto& contact = data.network.contacts[c];
    auto& force = data.network.forces[c];
    in >> contact.i >> contact.j;
    if (version >= 2) in >> data.overlap[c];
    in >> force.fn >> force.ft >> force.kn >> force.kt;
    if (in && (contact.i >= particles || contact.j >= particles)) {
      throw std::runtime_error(fmt::format("{}: contact {} names a particle beyond the {} listed",
                                           path.string(), c, particles));
    }
  }
  if (!in) throw std::runtime_error(path.string() + " is truncated");
  return data;
}

std::string snapshot_name(std::size_t index) {
  return fmt::format("snapshot_{:06}.tsv", index);
}

}  // namespace gsx::layer
