#include "gsx/dem/material.hpp"

#include <cmath>

namespace gsx::dem {

int MaterialTable::add_material(std::string name, const Material& m) {
  if (find(name)) throw ConfigError("material \"" + name + "\" is defined twice");
  if (!(m.youngs_modulus > 0) || !std::isfinite(m.youngs_modulus)) {
    throw ConfigError("material \"" + name + "\": youngs_modulus must be > 0");
  }
  if (!(m.poisson_ratio > -1 && m.poisson_ratio <= 0.5)) {
    throw ConfigError("material \"" + name + "\": poisson_ratio must lie in (-1, 0.5]");
  }
  if (!(m.density > 0) || !std::isfinite(m.density)) {
    throw ConfigError("material \"" + name + "\": density must be > 0");
  }
  names_.push_back(std::move(name));
  materials_.push_back(m);
  grow();
  return size() - 1;
}

void MaterialTable::grow() {
  const int n = size();
  std::vector<std::optional<PairCoefficients>> next(static_cast<std::size_t>(n * n));
  for (int a = 0; a + 1 < n; ++a) {
    for (int b = 0; b + 1 < n; ++b) next[a * n + b] = pairs_[a * (n - 1) + b];
  }
  pairs_ = std::move(next);
}

void MaterialTable::set_pair(int a, int b, const PairCoefficients& c) {
  if (a < 0 || b < 0 || a >= size() || b >= size()) {
    throw ConfigError("pair refers to a material that does not exist");
  }
  const std::string which = "pair \"" + names_[a] + "\"-\"" + names_[b] + "\"";
  if (!(c.restitution > 0 && c.restitution <= 1)) {
    throw ConfigError(which + ": restitution must lie in (0, 1]");
  }
  if (!(c.friction >= 0) || !std::isfinite(c.friction)) {
    throw ConfigError(which + ": friction must be >= 0");
  }
  if (has_pair(a, b)) throw ConfigError(which + " is defined twice");
  pairs_[a * size() + b] = c;
  pairs_[b * size() + a] = c;
}

void MaterialTable::set_friction(int a, int b, double friction) {
  PairCoefficients c = pair(a, b);
  if (!(friction >= 0) || !std::isfinite(friction)) {
    throw ConfigError("pair \"" + names_[a] + "\"-\"" + names_[b] + "\": friction must be >= 0");
  }
  c.friction = friction;
  pairs_[a * size() + b] = c;
  pairs_[b * size() + a] = c;
}

std::optional<int> MaterialTable::find(std::string_view name) const {
  for (int i = 0; i < size(); ++i) {
    if (names_[i] == name) return i;
  }
  return std::nullopt;
}

bool MaterialTable::has_pair(int a, int b) const {
  return a >= 0 && b >= 0 && a < size() && b < size() && pairs_[a * size() + b].has_value();
}

const PairCoefficients& MaterialTable::pair(int a, int b) const {
  if (!has_pair(a, b)) {
    const std::string na = a >= 0 && a < size() ? names_[a] : "?";
    const std::string nb = b >= 0 && b < size() ? names_[b] : "?";
    throw ConfigError("no pair entry for materials \"" + na + "\" and \"" + nb +
                      "\": add one with their restitution and friction (mixed pairs are not "
                      "derived from the pure ones)");
  }
  return *pairs_[a * size() + b];
}

}  // namespace gsx::dem
