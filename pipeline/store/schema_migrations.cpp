#include "store/schema_migrations.hpp"

#include <fmt/format.h>

#include "util/embedded_text.hpp"

namespace gsx::store {

int current_schema_version() {
  return static_cast<int>(embedded::schema_migrations().size());
}

void migrate(Database& db) {
  const int found = db.user_version();
  const auto migrations = embedded::schema_migrations();
  if (found > current_schema_version()) {
    throw SqliteError(
        fmt::format("the database has schema version {}, newer than this gsx "
                    "knows ({}); use a newer gsx",
                    found, current_schema_version()));
  }
  for (int version = found; version < current_schema_version(); ++version) {
    Transaction transaction(db);
    db.execute(migrations[static_cast<std::size_t>(version)].text);
    db.execute(fmt::format("PRAGMA user_version = {}", version + 1));
    transaction.commit();
  }
}

}  // namespace gsx::store
