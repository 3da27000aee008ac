#include "vtk/snapshot_vtk.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vtk/vtk_polydata.hpp"

namespace gsx::vtk {
namespace {

using Type = DataArray::Type;

DataArray time_field(double time) {
  return {"TIME", Type::float64, 1, {time}};
}

DataArray vectors(const char* name, const std::vector<std::array<double, 3>>& v) {
  DataArray a{name, Type::float32, 3, {}};
  a.values.reserve(3 * v.size());
  for (const auto& x : v) a.values.insert(a.values.end(), x.begin(), x.end());
  return a;
}

// The separation d along axis a of the cell: its image nearest to zero on a periodic axis.
double nearest_image(double d, const Cell& cell, int a) {
  if (!cell.periodic[a]) return d;
  const double length = cell.hi[a] - cell.lo[a];
  return d - length * std::nearbyint(d / length);
}

std::string particles_file(const layer::SnapshotData& s, double time,
                           const ParticleMeasures* measures) {
  const std::size_t n = s.position.size();
  PolyData data;
  data.points = s.position;
  data.vertex_per_point = true;
  data.field_data.push_back(time_field(time));
  data.point_data.push_back({"radius", Type::float32, 1, s.radius});
  data.point_data.push_back(vectors("velocity", s.velocity));
  data.point_data.push_back(vectors("angular_velocity", s.angular_velocity));
  DataArray body{"body", Type::int32, 1, {}};
  body.values.assign(s.body.begin(), s.body.end());
  DataArray id{"id", Type::int32, 1, std::vector<double>(n)};
  for (std::size_t p = 0; p < n; ++p) id.values[p] = static_cast<double>(p);
  data.point_data.push_back(std::move(body));
  data.point_data.push_back(std::move(id));
  if (measures != nullptr) {
    data.point_data.push_back({"b", Type::float32, 1, measures->b});
    DataArray z{"z", Type::int32, 1, {}};
    z.values.assign(measures->z.begin(), measures->z.end());
    data.point_data.push_back(std::move(z));
    if (!measures->pe.empty()) data.point_data.push_back({"pe", Type::float32, 1, measures->pe});
  }
  return format_polydata(data);
}

std::string contacts_file(const layer::SnapshotData& s, double time, const Cell& cell) {
  const auto& contacts = s.network.contacts;
  PolyData data;
  data.field_data.push_back(time_field(time));
  data.points.reserve(2 * contacts.size());
  DataArray overlap{"overlap", Type::float32, 1, {}}, fn{"fn", Type::float32, 1, {}},
      ft{"ft", Type::float32, 1, {}}, kn{"kn", Type::float32, 1, {}},
      kt{"kt", Type::float32, 1, {}}, i{"i", Type::int32, 1, {}}, j{"j", Type::int32, 1, {}};
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const auto& a = s.position[contacts[c].i];
    const auto& b = s.position[contacts[c].j];
    data.points.push_back(a);
    data.points.push_back({a[0] + nearest_image(b[0] - a[0], cell, 0),
                           a[1] + nearest_image(b[1] - a[1], cell, 1),
                           a[2] + nearest_image(b[2] - a[2], cell, 2)});
    data.lines.push_back({static_cast<std::int64_t>(2 * c), static_cast<std::int64_t>(2 * c + 1)});
    overlap.values.push_back(c < s.overlap.size() ? s.overlap[c] : 0.0);
    const network::ContactForce f =
        s.network.has_forces() ? s.network.forces[c] : network::ContactForce{};
    fn.values.push_back(f.fn);
    ft.values.push_back(f.ft);
    kn.values.push_back(f.kn);
    kt.values.push_back(f.kt);
    i.values.push_back(static_cast<double>(contacts[c].i));
    j.values.push_back(static_cast<double>(contacts[c].j));
  }
  for (DataArray* a : {&overlap, &fn, &ft, &kn, &kt, &i, &j})
    data.cell_data.push_back(std::move(*a));
  return format_polydata(data);
}

std::string box_file(double time, const Cell& cell) {
  PolyData data;
  data.field_data.push_back(time_field(time));
  data.field_data.push_back({"lo", Type::float64, 3, {cell.lo.begin(), cell.lo.end()}});
  data.field_data.push_back({"hi", Type::float64, 3, {cell.hi.begin(), cell.hi.end()}});
  data.field_data.push_back(
      {"periodic", Type::int32, 3, {cell.periodic.begin(), cell.periodic.end()}});
  // Corner k is at hi along axis a when bit a of k is set; an edge joins corners one bit apart.
  for (int k = 0; k < 8; ++k) {
    std::array<double, 3> corner{};
    for (int a = 0; a < 3; ++a) corner[a] = (k >> a) & 1 ? cell.hi[a] : cell.lo[a];
    data.points.push_back(corner);
  }
  for (int k = 0; k < 8; ++k) {
    for (const int bit : {1, 2, 4}) {
      if ((k & bit) == 0) data.lines.push_back({k, k | bit});
    }
  }
  return format_polydata(data);
}

}  // namespace

Cell layer_cell(const layer::SnapshotData& snapshot, double lx, double lz) {
  double y_low = std::numeric_limits<double>::infinity();
  double y_high = -y_low;
  for (std::size_t p = 0; p < snapshot.position.size(); ++p) {
    y_low = std::min(y_low, snapshot.position[p][1] - snapshot.radius[p]);
    y_high = std::max(y_high, snapshot.position[p][1] + snapshot.radius[p]);
  }
  if (snapshot.position.empty()) y_low = y_high = 0;
  return {{0, y_low, 0}, {lx, y_high, lz}, {true, false, false}};  // walls bound z
}

SnapshotVtk snapshot_vtk(const layer::SnapshotData& snapshot, double time, const Cell& cell,
                         const ParticleMeasures* measures) {
  return {particles_file(snapshot, time, measures), contacts_file(snapshot, time, cell),
          box_file(time, cell)};
}

}  // namespace gsx::vtk
