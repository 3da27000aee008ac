// The VTK PolyData writer (vtk/vtk_polydata.hpp): the appended section holds every array behind
// its byte count at the offset the XML gives, arrays that do not fit are refused by name, and a
// collection's file names are escaped. (tests/integration/vtk_files_test.py reads the files with
// VTK itself.)
#include "vtk/vtk_polydata.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace gsx::vtk {
namespace {

// The UInt64 byte count of the block at `offset` of the appended section.
std::uint64_t block_size(const std::string& file, std::size_t offset) {
  const std::size_t data = file.find("<AppendedData encoding=\"raw\">");
  const std::size_t start = file.find('_', data) + 1;
  std::uint64_t size = 0;
  std::memcpy(&size, file.data() + start + offset, sizeof size);
  return size;
}

TEST(VtkPolyData, EveryArrayIsAtItsOffsetWithItsByteCount) {
  PolyData data;
  data.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  data.vertex_per_point = true;
  data.lines = {{0, 1}, {1, 2}};
  data.point_data.push_back({"radius", DataArray::Type::float32, 1, {1, 2, 3}});
  data.point_data.push_back({"velocity", DataArray::Type::float64, 3, std::vector<double>(9, 0.5)});
  data.cell_data.push_back({"kind", DataArray::Type::int32, 1, {0, 0, 0, 1, 1}});
  data.field_data.push_back({"TIME", DataArray::Type::float64, 1, {2.5}});
  const std::string file = format_polydata(data);
  EXPECT_NE(file.find("NumberOfPoints=\"3\" NumberOfVerts=\"3\" NumberOfLines=\"2\""),
            std::string::npos);
  // In the order written: TIME, radius, velocity, kind, points, verts (2), lines (2).
  const std::vector<std::uint64_t> expected{8, 12, 72, 20, 36, 24, 24, 32, 16};
  std::vector<std::uint64_t> sizes;
  const std::string key = "offset=\"";
  for (auto at = file.find(key); at != std::string::npos; at = file.find(key, at + 1)) {
    sizes.push_back(block_size(file, std::stoul(file.substr(at + key.size()))));
  }
  EXPECT_EQ(sizes, expected);
}

TEST(VtkPolyData, AnArrayOfTheWrongLengthOrALineToNoPointIsRefused) {
  PolyData data;
  data.points = {{0, 0, 0}, {1, 0, 0}};
  data.point_data.push_back({"radius", DataArray::Type::float32, 1, {1, 2, 3}});
  try {
    format_polydata(data);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("radius"), std::string::npos) << e.what();
  }
  data.point_data.clear();
  data.lines = {{0, 2}};
  EXPECT_THROW(format_polydata(data), std::invalid_argument);
}

TEST(VtkCollection, ListsEachDataSetWithItsTimeAndPartEscapingNames) {
  const std::string pvd =
      format_collection({{0.25, 0, "a&b/particles_0.vtp"}, {1e-7, 2, "\"q\".vtp"}});
  EXPECT_NE(pvd.find("timestep=\"0.25\" group=\"\" part=\"0\" file=\"a&amp;b/particles_0.vtp\""),
            std::string::npos)
      << pvd;
  EXPECT_NE(pvd.find("timestep=\"1e-07\" group=\"\" part=\"2\" file=\"&quot;q&quot;.vtp\""),
            std::string::npos)
      << pvd;
}

}  // namespace
}  // namespace gsx::vtk
