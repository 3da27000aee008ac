#include "liggghts/layer_export.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <gsx/dem/world.hpp>
#include <numbers>
#include <stdexcept>

namespace gsx::liggghts {
namespace {

constexpr int kGouge = 1, kBottom = 2, kTop = 3, kWall = 4;

int atom_type(std::int32_t body) {
  return body < 0 ? kGouge : body == 0 ? kBottom : kTop;
}

// A per-type-pair matrix of `value`, with `wall_value` for pairs with the z walls (type 4).
std::string pair_matrix(double value, double wall_value) {
  std::string m;
  for (int i = 1; i <= 4; ++i) {
    m += " &\n ";
    for (int j = 1; j <= 4; ++j)
      m += fmt::format(" {}", i == kWall || j == kWall ? wall_value : value);
  }
  return m;
}

}  // namespace

LayerExport export_layer(const dem::ShearedLayer& layer, const LayerExportOptions& options) {
  const dem::World& world = layer.world();
  const dem::Particles& p = world.particles();
  const dem::LayerSpec& spec = layer.spec();
  if (world.bodies().size() != 2) throw std::logic_error("a layer has two plates");
  const double plate_mass = options.plate_mass.value_or(world.bodies()[1].mass);
  std::size_t top_grains = 0;
  double y_low = 0;
  double y_high = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    top_grains += atom_type(p.body[i]) == kTop ? 1 : 0;
    y_low = std::min(y_low, p.position[i].y() - p.radius[i]);
    y_high = std::max(y_high, p.position[i].y() + p.radius[i]);
  }
  // Room for the top plate to rise (dilation); an atom leaving a fixed boundary is lost.
  y_low -= spec.d_max;
  y_high += 10 * spec.d_max;

  LayerExport out;
  out.data = fmt::format(
      "LIGGGHTS data file written by gsx export liggghts: {}\n\n{} atoms\n4 atom types\n\n"
      "0 {:.17g} xlo xhi\n{:.17g} {:.17g} ylo yhi\n0 {:.17g} zlo zhi\n\nAtoms\n\n",
      options.provenance, p.size(), spec.length_x, y_low, y_high, spec.depth_z);
  // atom_style granular: id type diameter density x y z. The top plate's grains share its mass
  // equally: fix rigid sums them into the body's mass.
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int type = atom_type(p.body[i]);
    const double volume = 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[i], 3);
    const double density =
        type == kTop ? plate_mass / static_cast<double>(top_grains) / volume : p.mass[i] / volume;
    out.data +=
        fmt::format("{} {} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", i + 1, type, 2 * p.radius[i],
                    density, p.position[i].x(), p.position[i].y(), p.position[i].z());
  }
  out.data += "\nVelocities\n\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int type = atom_type(p.body[i]);
    // The plate's grains all at the plate's velocity: fix rigid takes the body's from them (no
    // spin: the same velocity everywhere has no angular momentum about the centre of mass).
    const dem::Vec3 v = type == kTop      ? dem::Vec3(options.shear_velocity, p.velocity[i].y(), 0)
                        : type == kBottom ? dem::Vec3::Zero()
                                          : p.velocity[i];
    const dem::Vec3 w = type == kGouge ? p.angular_velocity[i] : dem::Vec3::Zero();
    out.data += fmt::format("{} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", i + 1, v.x(),
                            v.y(), v.z(), w.x(), w.y(), w.z());
  }

  const double load = layer.load_force();
  const auto every = [&](double interval) {
    return std::max<std::uint64_t>(1, layer.steps_for(interval));
  };
  const dem::Material& m = spec.grain;
  out.script = fmt::format(
      R"(# LIGGGHTS 3.8 input written by gsx export liggghts: {provenance}
# The layer as gsx shears it: Hertz-Mindlin with history (the paper's eqs. 3-8, LIGGGHTS' model
# hertz tangential history), types 1 gouge, 2 bottom plate grains (frozen), 3 top plate grains
# (one rigid body, fix rigid: x at the shear velocity, y free under the load {load:.17g} N with the
# plate's mass {plate_mass:.17g} kg, z held, no rotation), 4 the frictionless z walls.
# Departures from gsx:
# - m* of a contact with a top plate grain: LIGGGHTS takes the body's mass (M m / (M + m) with the
#   gouge grain's m; pair_gran_base.h), gsx the gouge grain's m (a rigid plate as infinitely
#   heavy); for a plate of a few hundred grain masses they differ by well under 1%. Across the
#   periodic boundary LIGGGHTS 3.8 gives ghost plate atoms their own grain's mass instead (it
#   sends the body's mass as an integer number of kg, pair_gran.cpp), so those contacts are
#   damped as between two grains. Frozen bottom grains are infinitely heavy in both.
# - A shearing layer's contacts start here with no tangential displacement: its contact history
#   (the tangential springs of eq. 6) is not in a data file, so the first contact-lifetime of
#   the run carries less friction than gsx's continuation does.
# Run: liggghts -in layer.in   (reads layer.data; writes atoms.dump, contacts.dump, thermo lines
# "step time fx fy" with the gouge's force on the top plate: sigma = fy / A, tau = -fx / A,
# A = {area:.17g} m^2)
atom_style granular
atom_modify map array
boundary p f f
newton off
communicate single vel yes
units si
hard_particles yes

read_data layer.data
neighbor {skin:.17g} bin
neigh_modify delay 0

fix m1 all property/global youngsModulus peratomtype {y} {y} {y} {y}
fix m2 all property/global poissonsRatio peratomtype {nu} {nu} {nu} {nu}
fix m3 all property/global coefficientRestitution peratomtypepair 4{restitution}
fix m4 all property/global coefficientFriction peratomtypepair 4{friction}
pair_style gran model hertz tangential history
pair_coeff * *
timestep {dt:.17g}

group gouge type 1
group bottom type 2
group top type 3
neigh_modify exclude type 2 2
neigh_modify exclude type 3 3
neigh_modify exclude type 2 3

fix zlo all wall/gran model hertz tangential history primitive type 4 zplane 0.0
fix zhi all wall/gran model hertz tangential history primitive type 4 zplane {lz:.17g}

fix integrate gouge nve/sphere
fix frozen bottom freeze
# The top plate: the load, its share on each grain (f_load is the plate's force from the gouge
# before it is added), then one rigid body that keeps its x velocity, moves freely in y and
# neither moves in z nor turns. addforce is defined first so that the body's first half-step
# has the load.
fix load top addforce 0.0 {load_per_grain:.17g} 0.0
fix plate top rigid single force * off on off torque * off off off

compute contacts all pair/gran/local id force delta
dump atoms all custom {snapshot_every} atoms.dump id type x y z radius vx vy vz
dump_modify atoms format "%d %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g"
dump contacts all local {snapshot_every} contacts.dump c_contacts[1] c_contacts[2] c_contacts[3] c_contacts[4] c_contacts[5] c_contacts[6] c_contacts[7]
dump_modify contacts format "%.17g %.17g %.17g %.17g %.17g %.17g %.17g"
thermo_style custom step time f_load[1] f_load[2]
thermo_modify format float %.17g norm no
thermo {sample_every}
run {steps}
)",
      fmt::arg("provenance", options.provenance), fmt::arg("load", load),
      fmt::arg("plate_mass", plate_mass), fmt::arg("area", spec.length_x * spec.depth_z),
      fmt::arg("skin", spec.skin), fmt::arg("y", fmt::format("{:.17g}", m.youngs_modulus)),
      fmt::arg("nu", fmt::format("{:.17g}", m.poisson_ratio)),
      fmt::arg("restitution", pair_matrix(spec.restitution, spec.restitution)),
      fmt::arg("friction", pair_matrix(spec.friction, 0.0)), fmt::arg("dt", spec.timestep),
      fmt::arg("lz", spec.depth_z),
      fmt::arg("load_per_grain", -load / static_cast<double>(top_grains)),
      fmt::arg("snapshot_every", every(options.snapshot_interval)),
      fmt::arg("sample_every", every(options.sample_interval)), fmt::arg("steps", options.steps));
  return out;
}

}  // namespace gsx::liggghts
