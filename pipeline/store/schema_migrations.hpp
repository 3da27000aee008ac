#pragma once
// Brings a results database to the schema compiled into this binary: migration i (the i-th file
// of results_schema/migrations/) runs in its own transaction and sets PRAGMA user_version = i+1.
#include "store/sqlite.hpp"

namespace gsx::store {

int current_schema_version();
// Throws SqliteError if the database is newer than this binary knows.
void migrate(Database& db);

}  // namespace gsx::store
