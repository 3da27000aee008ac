#include "store/build_info.hpp"

#include <fmt/format.h>
#include <spdlog/version.h>

#include <Eigen/Core>
#include <boost/version.hpp>
#include <nlohmann/json.hpp>

#include "store/sqlite.hpp"

namespace gsx::store {

const BuildInfo& build_info() {
  static const BuildInfo info{
      GSX_VERSION,
      GSX_GIT_COMMIT,
      GSX_COMPILER,
      fmt::format("{} ({})", GSX_CXX_FLAGS, GSX_BUILD_TYPE),
      fmt::format("{}.{}.{}", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION),
      fmt::format("{}.{}.{}", BOOST_VERSION / 100000, BOOST_VERSION / 100 % 1000,
                  BOOST_VERSION % 100),
      sqlite_version(),
      fmt::format("{}.{}.{}", NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
                  NLOHMANN_JSON_VERSION_PATCH),
      fmt::format("{}.{}.{}", SPDLOG_VER_MAJOR, SPDLOG_VER_MINOR, SPDLOG_VER_PATCH),
  };
  return info;
}

}  // namespace gsx::store
