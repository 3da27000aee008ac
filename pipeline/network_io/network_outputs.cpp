#include "network_io/network_outputs.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace gsx::network_io {
namespace {

// Temporary name, fsync, rename, fsync of the directory.
void write_atomically(const std::filesystem::path& path, const std::string& content) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  const auto fail = [&](const char* what) {
    throw std::runtime_error(
        fmt::format("{} {}: {}", what, temporary.string(), std::strerror(errno)));
  };
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("cannot create");
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      fail("cannot write");
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    ::close(fd);
    fail("cannot sync");
  }
  if (::close(fd) != 0) fail("cannot close");
  std::filesystem::rename(temporary, path);
  const int dir = ::open(path.parent_path().c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

}  // namespace

std::string particles_csv(const SnapshotFiles& files, const network::ContactGraph& graph,
                          const network::SnapshotAnalysis& analysis) {
  const auto& p = analysis.particles;
  const bool pe = !p.pe.empty();
  std::string out = pe ? "id,b,z,pe\n" : "id,b,z\n";
  const auto particle = graph.particle_of_node();
  for (std::size_t v = 0; v < particle.size(); ++v) {
    // 17 significant digits: the doubles read back exactly.
    out += fmt::format("{},{:.17g},{}", files.ids[particle[v]], p.b[v], p.z[v]);
    out += pe ? fmt::format(",{:.17g}\n", p.pe[v]) : std::string("\n");
  }
  return out;
}

std::string summary_json(const network::SnapshotAnalysis& analysis) {
  const network::SnapshotSummary& s = analysis.summary;
  nlohmann::ordered_json j;
  j["nodes"] = s.nodes;
  j["contacts"] = s.contacts;
  j["b_mean"] = s.b_mean;
  j["b_max"] = s.b_max;
  nlohmann::ordered_json quantiles;
  for (std::size_t q = 0; q < network::kBQuantileLevels.size(); ++q)
    quantiles[fmt::format("{}", network::kBQuantileLevels[q])] = s.b_quantiles[q];
  j["b_quantiles"] = quantiles;
  j["z_mean"] = s.z_mean;
  j["rattler_fraction_z_below_2"] = s.rattler_fraction_z_below_2;
  j["rattler_fraction_z0"] = s.rattler_fraction_z0;
  j["components"] = s.components;
  j["largest_component"] = s.largest_component;
  j["mean_path_length"] = s.mean_path_length;
  if (s.has_pe) j["pe_total"] = s.pe_total;
  j["b_ccdf"] = {{"b", network::ccdf_grid()}, {"fraction_at_least", s.b_ccdf}};
  j["b_normalisation"] =
      "unordered pairs of other nodes / ((N-1)(N-2)/2), N = nodes: networkx normalized=True";
  return j.dump(2) + "\n";
}

void write_network_outputs(const std::filesystem::path& dir, const SnapshotFiles& files,
                           const network::ContactGraph& graph,
                           const network::SnapshotAnalysis& analysis) {
  std::filesystem::create_directories(dir);
  write_atomically(dir / "particles.csv", particles_csv(files, graph, analysis));
  write_atomically(dir / "summary.json", summary_json(analysis));
}

}  // namespace gsx::network_io
