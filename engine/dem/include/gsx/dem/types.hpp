#pragma once
// Basic types of the DEM engine. SI units everywhere.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace gsx::dem {

using Vec3 = Eigen::Vector3d;

// A configuration the engine cannot run (missing pair entry, unsafe timestep, bad body member...).
// The message names what to change; the pipeline maps it to the JSON path.
class ConfigError : public std::invalid_argument {
 public:
  explicit ConfigError(const std::string& message) : std::invalid_argument(message) {}
};

}  // namespace gsx::dem
