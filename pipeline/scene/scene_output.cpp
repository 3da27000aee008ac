#include "scene/scene_output.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <string>

#include "util/atomic_file.hpp"
#include "util/environment_error.hpp"
#include "vtk/snapshot_vtk.hpp"

namespace gsx::scene {
namespace {

const char* kParticlesName = "particles.csv";
const char* kContactsName = "contacts.csv";
const char* kVtkName = "vtk";
const char* kCollectionName = "particles.pvd";

std::filesystem::path temporary(const std::filesystem::path& dir, const char* name) {
  return dir / (std::string(".") + name + ".tmp");
}

std::FILE* open_for_writing(const std::filesystem::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw util::EnvironmentError("cannot write", path, errno);
  return f;
}

// publish_file() fsyncs before renaming.
void close_checked(std::FILE*& f, const std::filesystem::path& path) {
  const bool ok = std::fflush(f) == 0 && std::ferror(f) == 0;
  const int error = errno;
  const bool closed = std::fclose(f) == 0;
  f = nullptr;
  if (!ok || !closed) throw util::EnvironmentError("cannot write", path, ok ? errno : error);
}

// The world's state as a snapshot for the VTK files: every particle (body -1), the contacts
// between particles (not those with walls), forces as magnitudes.
layer::SnapshotData state_of(const dem::World& world) {
  const dem::Particles& p = world.particles();
  layer::SnapshotData s;
  s.step = world.step_count();
  s.time = world.time();
  s.grain_count = p.size();
  s.network.particle_count = p.size();
  for (std::size_t i = 0; i < p.size(); ++i) {
    s.position.push_back({p.position[i].x(), p.position[i].y(), p.position[i].z()});
    s.radius.push_back(p.radius[i]);
    s.body.push_back(-1);
    s.velocity.push_back({p.velocity[i].x(), p.velocity[i].y(), p.velocity[i].z()});
    const dem::Vec3& w = p.angular_velocity[i];
    s.angular_velocity.push_back({w.x(), w.y(), w.z()});
  }
  for (const dem::ContactRecord& c : world.contacts()) {
    if (c.j < 0) continue;
    s.network.contacts.push_back(
        {static_cast<network::ParticleId>(c.i), static_cast<network::ParticleId>(c.j)});
    s.network.forces.push_back({std::abs(c.fn), c.ft, c.kn, c.kt});
    s.overlap.push_back(c.overlap);
  }
  return s;
}

vtk::Cell cell_of(const dem::Box& box) {
  return {{box.lo.x(), box.lo.y(), box.lo.z()}, {box.hi.x(), box.hi.y(), box.hi.z()}, box.periodic};
}

}  // namespace

SceneOutput::SceneOutput(const std::filesystem::path& directory, bool vtk)
    : directory_(directory), vtk_(vtk) {
  if (vtk_) {
    std::filesystem::remove_all(temporary(directory_, kVtkName));
    std::filesystem::create_directories(temporary(directory_, kVtkName));
  }
  particles_ = open_for_writing(temporary(directory_, kParticlesName));
  contacts_ = open_for_writing(temporary(directory_, kContactsName));
  std::fputs("step,time,id,x,y,z,vx,vy,vz,wx,wy,wz\n", particles_);
  std::fputs("step,time,i,j,overlap,fn,ft\n", contacts_);
}

SceneOutput::~SceneOutput() {
  if (finished_) return;
  if (particles_) std::fclose(particles_);
  if (contacts_) std::fclose(contacts_);
  std::error_code ignored;
  std::filesystem::remove(temporary(directory_, kParticlesName), ignored);
  std::filesystem::remove(temporary(directory_, kContactsName), ignored);
  std::filesystem::remove_all(temporary(directory_, kVtkName), ignored);
}

void SceneOutput::write(const dem::World& world) {
  const auto step = static_cast<unsigned long long>(world.step_count());
  const double t = world.time();
  const dem::Particles& p = world.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const dem::Vec3& x = p.position[i];
    const dem::Vec3& v = p.velocity[i];
    const dem::Vec3& w = p.angular_velocity[i];
    std::fprintf(particles_,
                 "%llu,%.17g,%zu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", step, t,
                 i, x.x(), x.y(), x.z(), v.x(), v.y(), v.z(), w.x(), w.y(), w.z());
  }
  for (const dem::ContactRecord& c : world.contacts()) {
    std::fprintf(contacts_, "%llu,%.17g,%d,%d,%.17g,%.17g,%.17g\n", step, t, c.i, c.j, c.overlap,
                 std::abs(c.fn), c.ft);
  }
  if (vtk_) {
    const vtk::SnapshotVtk files = vtk::snapshot_vtk(state_of(world), t, cell_of(world.box()));
    int part = 0;
    for (const auto& [kind, text] : files.parts()) {
      const std::string name = fmt::format("{}_{:06}.vtp", kind, outputs_);
      util::write_file_atomically(temporary(directory_, kVtkName) / name, *text);  // fsynced
      vtk_entries_.push_back({t, part++, std::string(kVtkName) + "/" + name});
    }
  }
  ++outputs_;
}

void SceneOutput::finish() {
  close_checked(particles_, temporary(directory_, kParticlesName));
  close_checked(contacts_, temporary(directory_, kContactsName));
  util::publish_file(temporary(directory_, kParticlesName), directory_ / kParticlesName);
  util::publish_file(temporary(directory_, kContactsName), directory_ / kContactsName);
  // The collection goes first, so that a crash never leaves one naming files of another run.
  std::filesystem::remove(directory_ / kCollectionName);
  std::filesystem::remove_all(directory_ / kVtkName);
  if (vtk_) {
    std::filesystem::rename(temporary(directory_, kVtkName), directory_ / kVtkName);
    util::fsync_directory(directory_);
    util::write_file_atomically(directory_ / kCollectionName, vtk::format_collection(vtk_entries_));
  }
  finished_ = true;
}

}  // namespace gsx::scene
