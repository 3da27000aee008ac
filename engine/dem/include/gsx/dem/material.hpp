#pragma once
// Materials and the pair table. Each material gives Y, nu, rho; each pair of materials gives the
// restitution coefficient and the friction coefficient. A mixed pair without its own entry is an
// error, never a guess.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gsx/dem/types.hpp"

namespace gsx::dem {

struct Material {
  double youngs_modulus = 0;  // Y [Pa]
  double poisson_ratio = 0;   // nu [-]
  double density = 0;         // rho [kg/m^3]
};

struct PairCoefficients {
  double restitution = 1;  // e in (0, 1]
  double friction = 0;     // mu_c >= 0 (Coulomb coefficient)
};

class MaterialTable {
 public:
  // Adds a named material and returns its index. Throws ConfigError on a duplicate name or on
  // non-physical values (Y <= 0, nu outside (-1, 0.5], rho <= 0).
  int add_material(std::string name, const Material& material);
  // Sets the coefficients of the (unordered) pair a-b. Throws ConfigError if e is outside (0, 1]
  // or mu < 0, or if the pair is already set.
  void set_pair(int a, int b, const PairCoefficients& coefficients);
  // Replaces the friction coefficient of the pair a-b, which must have an entry. Throws
  // ConfigError if it has none or if mu < 0.
  void set_friction(int a, int b, double friction);

  int size() const { return static_cast<int>(materials_.size()); }
  const Material& material(int index) const { return materials_.at(index); }
  const std::string& name(int index) const { return names_.at(index); }
  std::optional<int> find(std::string_view name) const;
  bool has_pair(int a, int b) const;
  // Throws ConfigError naming both materials when the pair has no entry.
  const PairCoefficients& pair(int a, int b) const;

 private:
  std::vector<std::string> names_;
  std::vector<Material> materials_;
  std::vector<std::optional<PairCoefficients>> pairs_;  // size() x size(), symmetric
  void grow();
};

}  // namespace gsx::dem
