#include "scene/scene_output.hpp"

#include <cerrno>
#include <cmath>
#include <string>

#include "util/atomic_file.hpp"
#include "util/environment_error.hpp"

namespace gsx::scene {
namespace {

const char* kParticlesName = "particles.csv";
const char* kContactsName = "contacts.csv";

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

}  // namespace

SceneOutput::SceneOutput(const std::filesystem::path& directory) : directory_(directory) {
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
}

void SceneOutput::finish() {
  close_checked(particles_, temporary(directory_, kParticlesName));
  close_checked(contacts_, temporary(directory_, kContactsName));
  util::publish_file(temporary(directory_, kParticlesName), directory_ / kParticlesName);
  util::publish_file(temporary(directory_, kContactsName), directory_ / kContactsName);
  finished_ = true;
}

}  // namespace gsx::scene
