#pragma once
// VTK XML PolyData (.vtp), the file ParaView, VisIt and VTK's readers open, written with its data
// appended raw (binary, little-endian, 64-bit block headers) after the XML, so that an 8000-grain
// snapshot stays near a megabyte. Points with vertex cells (grains) or with line cells (contacts);
// arrays on points, on cells and on the whole file (field data: TIME, the box).
// Format: https://docs.vtk.org/en/latest/design_documents/VTKFileFormats.html (XML, "appended").
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace gsx::vtk {

// One named array: Float32, Float64 or Int32 values, `components` per tuple.
struct DataArray {
  enum class Type { float32, float64, int32 };
  std::string name;
  Type type = Type::float32;
  int components = 1;
  std::vector<double> values;  // converted to `type` when written

  std::size_t tuples() const { return values.size() / static_cast<std::size_t>(components); }
};

struct PolyData {
  std::vector<std::array<double, 3>> points;       // written as Float32
  bool vertex_per_point = false;                   // one vertex cell per point (grains)
  std::vector<std::array<std::int64_t, 2>> lines;  // point index pairs (contacts)
  std::vector<DataArray> point_data;               // one tuple per point
  std::vector<DataArray> cell_data;                // one tuple per cell (vertices, then lines)
  std::vector<DataArray> field_data;               // any number of tuples
};

// The whole .vtp file. Throws std::invalid_argument when an array's length does not match.
std::string format_polydata(const PolyData& data);

// One dataset of a .pvd collection: the file (relative to the .pvd), its time and part.
struct CollectionEntry {
  double time = 0;
  int part = 0;
  std::string file;
};

// A .pvd collection, which ParaView opens as a time series (one block per part).
std::string format_collection(const std::vector<CollectionEntry>& entries);

}  // namespace gsx::vtk
