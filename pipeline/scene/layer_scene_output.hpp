#pragma once
// The files of a layer run under `gsx simulate --out DIR` (docs/layer.md):
//   DIR/timeseries.csv                      one row per LayerSample (consolidation and shear)
//   DIR/snapshots/<step>.particles.csv      id,body,x,y,z,radius,vx,vy,vz,wx,wy,wz
//   DIR/snapshots/<step>.contacts.csv       i,j,overlap,fn,ft,kn,kt (j = -1 - k for z wall k)
//   DIR/checkpoints/<step>.ckpt             engine checkpoints (the newest two are kept)
// <step> is the step number, zero-padded to 12 digits. Numbers use 17 significant digits.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <vector>

#include "gsx/dem/layer_sample.hpp"

namespace gsx::scene {

// Appends rows to DIR/timeseries.csv; sync() makes what was written durable.
class TimeSeriesFile {
 public:
  // Creates the file with its header, or (append) opens an existing one at its end.
  TimeSeriesFile(const std::filesystem::path& path, bool append);
  ~TimeSeriesFile();
  TimeSeriesFile(const TimeSeriesFile&) = delete;
  TimeSeriesFile& operator=(const TimeSeriesFile&) = delete;

  void write(const dem::LayerSample& row);
  void sync();

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
};

// Keeps the header and the rows whose step is <= `step` (for a resumed run). Atomic.
void truncate_time_series(const std::filesystem::path& path, std::uint64_t step);

void write_snapshot(const std::filesystem::path& directory, const dem::LayerSnapshot& snapshot);
// Removes the snapshots taken after `step`.
void remove_snapshots_after(const std::filesystem::path& directory, std::uint64_t step);

std::filesystem::path checkpoint_path(const std::filesystem::path& directory, std::uint64_t step);
// Checkpoint files in `directory`, newest (highest step) first.
std::vector<std::filesystem::path> checkpoints_newest_first(const std::filesystem::path& directory);
// Deletes all but the newest `keep` checkpoints.
void prune_checkpoints(const std::filesystem::path& directory, std::size_t keep);

}  // namespace gsx::scene
