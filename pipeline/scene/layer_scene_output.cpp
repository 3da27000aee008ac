#include "scene/layer_scene_output.hpp"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "util/atomic_file.hpp"

namespace gsx::scene {
namespace {

constexpr const char* kHeader =
    "step,time,phase,shear_displacement,drive_displacement,shear_force,normal_force,mu,"
    "normal_stress,shear_stress,thickness,porosity,coordination,kinetic_energy,inertial_number,"
    "plate_velocity_x,plate_velocity_y\n";

std::string step_name(std::uint64_t step) {
  char name[32];
  std::snprintf(name, sizeof name, "%012llu", static_cast<unsigned long long>(step));
  return name;
}

// The step of a file named "<12 digits>.<rest>", if it is one.
std::optional<std::uint64_t> step_of(const std::filesystem::path& file) {
  const std::string name = file.filename().string();
  if (name.size() < 13 || name[12] != '.') return std::nullopt;
  if (!std::all_of(name.begin(), name.begin() + 12, [](char c) { return c >= '0' && c <= '9'; })) {
    return std::nullopt;
  }
  return std::stoull(name.substr(0, 12));
}

void append_line(std::string& out, const char* format, auto... values) {
  char line[512];
  const int n = std::snprintf(line, sizeof line, format, values...);
  out.append(line, static_cast<std::size_t>(n));
}

}  // namespace

TimeSeriesFile::TimeSeriesFile(const std::filesystem::path& path, bool append) : path_(path) {
  file_ = std::fopen(path.c_str(), append ? "a" : "w");
  if (file_ == nullptr) throw std::runtime_error("cannot write " + path.string());
  if (!append) std::fputs(kHeader, file_);
}

TimeSeriesFile::~TimeSeriesFile() {
  if (file_ != nullptr) std::fclose(file_);
}

void TimeSeriesFile::write(const dem::LayerSample& s) {
  std::fprintf(file_,
               "%llu,%.17g,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
               "%.17g,%.17g,%.17g\n",
               static_cast<unsigned long long>(s.step), s.time, dem::to_string(s.phase),
               s.shear_displacement, s.drive_displacement, s.shear_force, s.normal_force, s.mu,
               s.normal_stress, s.shear_stress, s.thickness, s.porosity, s.coordination,
               s.kinetic_energy, s.inertial_number, s.plate_velocity_x, s.plate_velocity_y);
}

void TimeSeriesFile::sync() {
  if (std::fflush(file_) != 0 || std::ferror(file_) != 0 || ::fsync(::fileno(file_)) != 0) {
    throw std::runtime_error("cannot write " + path_.string());
  }
}

void truncate_time_series(const std::filesystem::path& path, std::uint64_t step) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::string kept;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (!header) {
      const auto comma = line.find(',');
      if (comma == std::string::npos || std::stoull(line.substr(0, comma)) > step) break;
    }
    header = false;
    kept += line + "\n";
  }
  util::write_file_atomically(path, kept);
}

void write_snapshot(const std::filesystem::path& directory, const dem::LayerSnapshot& s) {
  std::string particles = "id,body,x,y,z,radius,vx,vy,vz,wx,wy,wz\n";
  for (std::size_t i = 0; i < s.position.size(); ++i) {
    const dem::Vec3& x = s.position[i];
    const dem::Vec3& v = s.velocity[i];
    const dem::Vec3& w = s.angular_velocity[i];
    append_line(particles, "%zu,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                i, s.body[i], x.x(), x.y(), x.z(), s.radius[i], v.x(), v.y(), v.z(), w.x(), w.y(),
                w.z());
  }
  std::string contacts = "i,j,overlap,fn,ft,kn,kt\n";
  for (const dem::ContactRecord& c : s.contacts) {
    append_line(contacts, "%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g\n", c.i, c.j, c.overlap, c.fn, c.ft,
                c.kn, c.kt);
  }
  const std::string name = step_name(s.step);
  util::write_file_atomically(directory / (name + ".particles.csv"), particles);
  util::write_file_atomically(directory / (name + ".contacts.csv"), contacts);
}

void remove_snapshots_after(const std::filesystem::path& directory, std::uint64_t step) {
  if (!std::filesystem::exists(directory)) return;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    const auto s = step_of(entry.path());
    if (s && *s > step) std::filesystem::remove(entry.path());
  }
}

std::filesystem::path checkpoint_path(const std::filesystem::path& directory, std::uint64_t step) {
  return directory / (step_name(step) + ".ckpt");
}

std::vector<std::filesystem::path> checkpoints_newest_first(
    const std::filesystem::path& directory) {
  std::vector<std::pair<std::uint64_t, std::filesystem::path>> found;
  if (std::filesystem::exists(directory)) {
    for (const auto& entry : std::filesystem::directory_iterator(directory)) {
      const auto s = step_of(entry.path());
      if (s && entry.path().extension() == ".ckpt") found.emplace_back(*s, entry.path());
    }
  }
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::filesystem::path> paths;
  for (auto& f : found) paths.push_back(std::move(f.second));
  return paths;
}

void prune_checkpoints(const std::filesystem::path& directory, std::size_t keep) {
  const auto all = checkpoints_newest_first(directory);
  for (std::size_t k = keep; k < all.size(); ++k) std::filesystem::remove(all[k]);
}

}  // namespace gsx::scene
