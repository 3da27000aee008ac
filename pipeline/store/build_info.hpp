#pragma once
// What built this binary and what it links, for the provenance table.
#include <string>

namespace gsx::store {

struct BuildInfo {
  std::string gsx_version;
  std::string git_commit;
  std::string compiler;
  std::string compiler_flags;
  std::string eigen_version;
  std::string boost_version;
  std::string sqlite_version;
  std::string nlohmann_json_version;
  std::string spdlog_version;
};

const BuildInfo& build_info();

}  // namespace gsx::store
