#include "gsx/dem/checkpoint_world.hpp"

#include <string>
#include <vector>

namespace gsx::dem {
namespace {

void put_vectors(ByteWriter& w, const std::vector<Vec3>& v) {
  for (const Vec3& x : v) w.put(x);
}
void get_vectors(ByteReader& r, std::vector<Vec3>& v, std::size_t n) {
  v.resize(n);
  for (Vec3& x : v) x = r.get_vector3();
}
template <class T>
void put_scalars(ByteWriter& w, const std::vector<T>& v) {
  for (T x : v) w.put(x);
}
template <class T>
void get_scalars(ByteReader& r, std::vector<T>& v, std::size_t n) {
  v.resize(n);
  for (T& x : v) x = r.get<T>();
}

Bytes encode_materials(const MaterialTable& table) {
  ByteWriter w;
  w.put(static_cast<std::uint64_t>(table.size()));
  for (int m = 0; m < table.size(); ++m) {
    w.put(table.name(m));
    w.put(table.material(m).youngs_modulus);
    w.put(table.material(m).poisson_ratio);
    w.put(table.material(m).density);
  }
  for (int a = 0; a < table.size(); ++a) {
    for (int b = a; b < table.size(); ++b) {
      const bool set = table.has_pair(a, b);
      w.put(static_cast<std::uint8_t>(set));
      if (!set) continue;
      w.put(table.pair(a, b).restitution);
      w.put(table.pair(a, b).friction);
    }
  }
  return w.take();
}

MaterialTable decode_materials(const Bytes& bytes) {
  ByteReader r(bytes, "world.materials");
  MaterialTable table;
  const std::size_t n = r.get_count(32);
  for (std::size_t m = 0; m < n; ++m) {
    std::string name = r.get_string();
    Material material;
    material.youngs_modulus = r.get<double>();
    material.poisson_ratio = r.get<double>();
    material.density = r.get<double>();
    table.add_material(std::move(name), material);
  }
  for (int a = 0; a < table.size(); ++a) {
    for (int b = a; b < table.size(); ++b) {
      if (r.get<std::uint8_t>() == 0) continue;
      PairCoefficients pair;
      pair.restitution = r.get<double>();
      pair.friction = r.get<double>();
      table.set_pair(a, b, pair);
    }
  }
  r.expect_end();
  return table;
}

Bytes encode_params(const WorldParams& p) {
  ByteWriter w;
  w.put(p.box.lo);
  w.put(p.box.hi);
  for (bool periodic : p.box.periodic) w.put(static_cast<std::uint8_t>(periodic));
  w.put(p.gravity);
  w.put(p.timestep);
  w.put(p.skin);
  w.put(p.max_rayleigh_fraction);
  return w.take();
}

WorldParams decode_params(const Bytes& bytes) {
  ByteReader r(bytes, "world.params");
  WorldParams p;
  p.box.lo = r.get_vector3();
  p.box.hi = r.get_vector3();
  for (bool& periodic : p.box.periodic) periodic = r.get<std::uint8_t>() != 0;
  p.gravity = r.get_vector3();
  p.timestep = r.get<double>();
  p.skin = r.get<double>();
  p.max_rayleigh_fraction = r.get<double>();
  r.expect_end();
  return p;
}

Bytes encode_walls(const std::vector<Wall>& walls) {
  ByteWriter w;
  w.put(static_cast<std::uint64_t>(walls.size()));
  for (const Wall& wall : walls) {
    w.put(wall.point);
    w.put(wall.normal);
    w.put(static_cast<std::int32_t>(wall.material));
    w.put(static_cast<std::uint8_t>(wall.frictional));
  }
  return w.take();
}

std::vector<Wall> decode_walls(const Bytes& bytes) {
  ByteReader r(bytes, "world.walls");
  std::vector<Wall> walls(r.get_count(53));
  for (Wall& wall : walls) {
    wall.point = r.get_vector3();
    wall.normal = r.get_vector3();
    wall.material = r.get<std::int32_t>();
    wall.frictional = r.get<std::uint8_t>() != 0;
  }
  r.expect_end();
  return walls;
}

Bytes encode_particles(const Particles& p) {
  ByteWriter w;
  w.put(static_cast<std::uint64_t>(p.size()));
  put_vectors(w, p.position);
  put_vectors(w, p.velocity);
  put_vectors(w, p.angular_velocity);
  put_vectors(w, p.force);
  put_vectors(w, p.torque);
  for (const auto& image : p.image) {
    for (std::int32_t n : image) w.put(n);
  }
  put_scalars(w, p.radius);
  put_scalars(w, p.mass);
  put_scalars(w, p.inertia);
  put_scalars(w, p.material);
  put_scalars(w, p.body);
  return w.take();
}

Particles decode_particles(const Bytes& bytes) {
  ByteReader r(bytes, "world.particles");
  // 5 vectors, 3 image counters, 3 doubles and 2 integers per particle.
  const std::size_t n = r.get_count(5 * 24 + 12 + 24 + 8);
  Particles p;
  get_vectors(r, p.position, n);
  get_vectors(r, p.velocity, n);
  get_vectors(r, p.angular_velocity, n);
  get_vectors(r, p.force, n);
  get_vectors(r, p.torque, n);
  p.image.resize(n);
  for (auto& image : p.image) {
    for (std::int32_t& k : image) k = r.get<std::int32_t>();
  }
  get_scalars(r, p.radius, n);
  get_scalars(r, p.mass, n);
  get_scalars(r, p.inertia, n);
  get_scalars(r, p.material, n);
  get_scalars(r, p.body, n);
  r.expect_end();
  return p;
}

Bytes encode_bodies(const std::vector<RigidBody>& bodies) {
  ByteWriter w;
  w.put(static_cast<std::uint64_t>(bodies.size()));
  for (const RigidBody& b : bodies) {
    for (AxisMotion m : b.motion) w.put(static_cast<std::uint8_t>(m));
    w.put(b.position);
    w.put(b.velocity);
    w.put(b.mass);
    w.put(b.external_force);
    w.put(b.contact_force);
    w.put(b.contact_force_from_free);
    w.put(static_cast<std::uint64_t>(b.members.size()));
    put_scalars(w, b.members);
    put_vectors(w, b.member_offsets);
  }
  return w.take();
}

std::vector<RigidBody> decode_bodies(const Bytes& bytes) {
  ByteReader r(bytes, "world.bodies");
  std::vector<RigidBody> bodies(r.get_count(3 + 5 * 24 + 8 + 8));
  for (RigidBody& b : bodies) {
    for (AxisMotion& m : b.motion) {
      const auto code = r.get<std::uint8_t>();
      if (code > static_cast<std::uint8_t>(AxisMotion::kFree)) {
        throw CheckpointError("checkpoint section 'world.bodies': unknown axis motion " +
                              std::to_string(code));
      }
      m = static_cast<AxisMotion>(code);
    }
    b.position = r.get_vector3();
    b.velocity = r.get_vector3();
    b.mass = r.get<double>();
    b.external_force = r.get_vector3();
    b.contact_force = r.get_vector3();
    b.contact_force_from_free = r.get_vector3();
    const std::size_t n = r.get_count(4 + 24);
    get_scalars(r, b.members, n);
    get_vectors(r, b.member_offsets, n);
  }
  r.expect_end();
  return bodies;
}

Bytes encode_contacts(const std::vector<ContactHistoryEntry>& entries) {
  ByteWriter w;
  w.put(static_cast<std::uint64_t>(entries.size()));
  for (const ContactHistoryEntry& e : entries) {
    w.put(e.i);
    w.put(e.j);
    w.put(e.xi);
  }
  return w.take();
}

std::vector<ContactHistoryEntry> decode_contacts(const Bytes& bytes) {
  ByteReader r(bytes, "world.contacts");
  std::vector<ContactHistoryEntry> entries(r.get_count(4 + 4 + 24));
  for (ContactHistoryEntry& e : entries) {
    e.i = r.get<std::int32_t>();
    e.j = r.get<std::int32_t>();
    e.xi = r.get_vector3();
  }
  r.expect_end();
  return entries;
}

}  // namespace

void write_world_sections(const World& world, CheckpointFile& file) {
  file.add("world.materials", encode_materials(world.materials()));
  file.add("world.params", encode_params(world.params()));
  file.add("world.walls", encode_walls(world.walls()));
  ByteWriter clock;
  clock.put(world.step_count());
  clock.put(world.time());
  file.add("world.clock", clock.take());
  file.add("world.particles", encode_particles(world.particles()));
  file.add("world.bodies", encode_bodies(world.bodies()));
  file.add("world.contacts", encode_contacts(world.contact_history()));
}

std::unique_ptr<World> read_world_sections(const CheckpointFile& file,
                                           const WorldRestoreOptions& options) {
  MaterialTable materials = decode_materials(file.section("world.materials"));
  WorldParams params = decode_params(file.section("world.params"));
  params.threads = options.threads;
  const std::vector<Wall> walls = decode_walls(file.section("world.walls"));
  ByteReader clock(file.section("world.clock"), "world.clock");
  const auto step = clock.get<std::uint64_t>();
  const auto time = clock.get<double>();
  clock.expect_end();
  const Particles particles = decode_particles(file.section("world.particles"));
  const std::vector<RigidBody> bodies = decode_bodies(file.section("world.bodies"));
  const std::vector<ContactHistoryEntry> history = decode_contacts(file.section("world.contacts"));

  auto world = std::make_unique<World>(std::move(materials), params);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    ParticleSpec spec;
    spec.position = particles.position[i];
    spec.radius = particles.radius[i];
    spec.material = particles.material[i];
    world->add_particle(spec);
  }
  for (const Wall& wall : walls) world->add_wall(wall);
  for (const RigidBody& body : bodies) {
    RigidBodySpec spec;
    spec.members = body.members;
    spec.motion = body.motion;
    spec.velocity = body.velocity;
    spec.mass = body.mass;
    spec.external_force = body.external_force;
    world->add_body(spec);
  }
  if (options.before_resume) options.before_resume(*world);
  world->mutable_particles() = particles;
  world->mutable_bodies() = bodies;
  world->set_clock(step, time);
  world->restore_contact_history(history);
  world->resume();
  return world;
}

}  // namespace gsx::dem
