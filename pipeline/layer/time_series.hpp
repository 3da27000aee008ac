#pragma once
// The time series of a sheared layer, one format for the shear and consolidate stages and for
// `gsx simulate` layer scenes: tab-separated (util/tsv.hpp), a header of column names (those of
// the time_series table, results_schema/README.md), one line per dem::LayerSample. Numbers in
// shortest round-trip form.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <gsx/dem/layer_sample.hpp>
#include <string>

namespace gsx::layer {

std::string time_series_header();
// `time_origin` is subtracted from the engine's time (the shear counts from its start).
std::string time_series_row(const dem::LayerSample& sample, double time_origin);

// Appends rows to a time-series file; sync() makes what was written durable.
class TimeSeriesWriter {
 public:
  // Opens `path` for appending; creates it with the header if it does not exist.
  explicit TimeSeriesWriter(const std::filesystem::path& path);
  TimeSeriesWriter(const TimeSeriesWriter&) = delete;
  TimeSeriesWriter& operator=(const TimeSeriesWriter&) = delete;
  ~TimeSeriesWriter();

  void write(const dem::LayerSample& sample, double time_origin);
  void sync();
  std::uintmax_t bytes() const;  // of the file so far, after sync()

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
};

}  // namespace gsx::layer
