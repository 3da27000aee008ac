#include "vtk/vtk_polydata.hpp"

#include <fmt/format.h>

#include <bit>
#include <cstring>
#include <stdexcept>

namespace gsx::vtk {
namespace {

static_assert(std::endian::native == std::endian::little, "the files say LittleEndian");

const char* type_name(DataArray::Type type) {
  switch (type) {
    case DataArray::Type::float32:
      return "Float32";
    case DataArray::Type::float64:
      return "Float64";
    case DataArray::Type::int32:
      return "Int32";
  }
  return "";
}

template <typename T>
void append_values(std::string& block, const std::vector<double>& values) {
  for (const double v : values) {
    const T x = static_cast<T>(v);
    char bytes[sizeof(T)];
    std::memcpy(bytes, &x, sizeof(T));
    block.append(bytes, sizeof(T));
  }
}

// The appended section: every array's bytes behind a UInt64 byte count, in the order the XML
// references them by offset.
class AppendedData {
 public:
  // Adds an array's bytes and returns the offset the XML gives for it.
  std::size_t add(const std::string& bytes) {
    const std::size_t offset = data_.size();
    const std::uint64_t size = bytes.size();
    char header[sizeof size];
    std::memcpy(header, &size, sizeof size);
    data_.append(header, sizeof header);
    data_ += bytes;
    return offset;
  }
  const std::string& bytes() const { return data_; }

 private:
  std::string data_;
};

std::string array_bytes(const DataArray& a) {
  std::string block;
  switch (a.type) {
    case DataArray::Type::float32:
      append_values<float>(block, a.values);
      break;
    case DataArray::Type::float64:
      append_values<double>(block, a.values);
      break;
    case DataArray::Type::int32:
      append_values<std::int32_t>(block, a.values);
      break;
  }
  return block;
}

std::string int64_bytes(const std::vector<std::int64_t>& values) {
  std::string block(values.size() * sizeof(std::int64_t), '\0');
  if (!values.empty())
    std::memcpy(block.data(), values.data(), block.size());  // data() may be null
  return block;
}

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '&') {
      out += "&amp;";
    } else if (c == '<') {
      out += "&lt;";
    } else if (c == '>') {
      out += "&gt;";
    } else if (c == '"') {
      out += "&quot;";
    } else {
      out += c;
    }
  }
  return out;
}

std::string arrays_xml(const std::vector<DataArray>& arrays, std::size_t tuples, bool field,
                       AppendedData& appended, const std::string& indent) {
  std::string xml;
  for (const DataArray& a : arrays) {
    if (a.components < 1 || a.values.size() % static_cast<std::size_t>(a.components) != 0 ||
        (!field && a.tuples() != tuples)) {
      throw std::invalid_argument(fmt::format("VTK array {}: {} values for {} tuples of {}", a.name,
                                              a.values.size(), tuples, a.components));
    }
    xml += fmt::format(
        "{}<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\"{} format=\"appended\" "
        "offset=\"{}\"/>\n",
        indent, type_name(a.type), xml_escaped(a.name), a.components,
        field ? fmt::format(" NumberOfTuples=\"{}\"", a.tuples()) : std::string(),
        appended.add(array_bytes(a)));
  }
  return xml;
}

// A <Verts> or <Lines> element: connectivity and the end offset of each cell.
std::string cells_xml(const char* element, const std::vector<std::int64_t>& connectivity,
                      std::size_t points_per_cell, AppendedData& appended) {
  std::vector<std::int64_t> ends(connectivity.size() / points_per_cell);
  for (std::size_t c = 0; c < ends.size(); ++c) {
    ends[c] = static_cast<std::int64_t>((c + 1) * points_per_cell);
  }
  const std::size_t c_offset = appended.add(int64_bytes(connectivity));
  const std::size_t o_offset = appended.add(int64_bytes(ends));
  return fmt::format(
      "      <{0}>\n"
      "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" "
      "offset=\"{1}\"/>\n"
      "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\"{2}\"/>\n"
      "      </{0}>\n",
      element, c_offset, o_offset);
}

}  // namespace

std::string format_polydata(const PolyData& data) {
  AppendedData appended;
  const std::size_t n = data.points.size();
  const std::size_t vertices = data.vertex_per_point ? n : 0;
  for (const auto& line : data.lines) {
    for (const std::int64_t p : line) {
      if (p < 0 || static_cast<std::size_t>(p) >= n) {
        throw std::invalid_argument(fmt::format("VTK line to point {} of {}", p, n));
      }
    }
  }
  std::string xml = fmt::format(
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n"
      "  <PolyData>\n");
  if (!data.field_data.empty()) {
    xml += "    <FieldData>\n" + arrays_xml(data.field_data, 0, true, appended, "      ") +
           "    </FieldData>\n";
  }
  xml += fmt::format(
      "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"{}\" "
      "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
      n, vertices, data.lines.size());
  xml += "      <PointData>\n" + arrays_xml(data.point_data, n, false, appended, "        ") +
         "      </PointData>\n";
  xml += "      <CellData>\n" +
         arrays_xml(data.cell_data, vertices + data.lines.size(), false, appended, "        ") +
         "      </CellData>\n";
  DataArray points{"Points", DataArray::Type::float32, 3, {}};
  points.values.reserve(3 * n);
  for (const auto& p : data.points) points.values.insert(points.values.end(), p.begin(), p.end());
  xml += fmt::format(
      "      <Points>\n"
      "        <DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"appended\" "
      "offset=\"{}\"/>\n"
      "      </Points>\n",
      appended.add(array_bytes(points)));
  std::vector<std::int64_t> vertex_connectivity(vertices);
  for (std::size_t p = 0; p < vertices; ++p) vertex_connectivity[p] = static_cast<std::int64_t>(p);
  xml += cells_xml("Verts", vertex_connectivity, 1, appended);
  std::vector<std::int64_t> line_connectivity;
  line_connectivity.reserve(2 * data.lines.size());
  for (const auto& line : data.lines)
    line_connectivity.insert(line_connectivity.end(), line.begin(), line.end());
  xml += cells_xml("Lines", line_connectivity, 2, appended);
  xml +=
      "    </Piece>\n"
      "  </PolyData>\n"
      "  <AppendedData encoding=\"raw\">\n   _";
  xml += appended.bytes();
  xml += "\n  </AppendedData>\n</VTKFile>\n";
  return xml;
}

std::string format_collection(const std::vector<CollectionEntry>& entries) {
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const CollectionEntry& e : entries) {
    xml += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"{}\" file=\"{}\"/>\n",
                       e.time, e.part, xml_escaped(e.file));
  }
  xml += "  </Collection>\n</VTKFile>\n";
  return xml;
}

}  // namespace gsx::vtk
