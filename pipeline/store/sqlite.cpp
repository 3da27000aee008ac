#include "store/sqlite.hpp"

#include <sqlite3.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <utility>

#include "util/environment_error.hpp"

namespace gsx::store {
namespace {

// The machine refused (disk full, read-only medium, permission, an I/O error) rather than the
// SQL or the file's contents being wrong.
bool refused_by_the_machine(int rc) {
  const int primary = rc & 0xff;
  return primary == SQLITE_FULL || primary == SQLITE_IOERR || primary == SQLITE_READONLY ||
         primary == SQLITE_CANTOPEN || primary == SQLITE_PERM;
}

// The database file and the system's reason ("No space left on device") beside SQLite's message.
// SQLite finds a full disk without always keeping the errno.
std::string refusal(sqlite3* db, int rc, std::string_view what, const std::string& message) {
  const char* file = db ? sqlite3_db_filename(db, "main") : nullptr;
  int error = db ? sqlite3_system_errno(db) : 0;
  if (error == 0 && (rc & 0xff) == SQLITE_FULL) error = ENOSPC;
  return std::string(what) + " (" + (file && *file ? file : "database") + "): " + message +
         (error != 0 ? std::string(" (") + std::strerror(error) + ")" : "");
}

void check(sqlite3* db, int rc, std::string_view what) {
  if (rc == SQLITE_OK || rc == SQLITE_ROW || rc == SQLITE_DONE) return;
  const std::string message = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
  if (refused_by_the_machine(rc)) throw util::EnvironmentError(refusal(db, rc, what, message));
  throw SqliteError(std::string(what) + ": " + message);
}

// "file:" URI of a path with ?immutable=1 (RFC 3986 percent-encoding of what a URI reserves).
std::string immutable_uri(const std::filesystem::path& path) {
  std::string uri = "file:";
  for (const unsigned char c : std::filesystem::absolute(path).string()) {
    if (std::isalnum(c) || c == '/' || c == '.' || c == '_' || c == '-' || c == '~') {
      uri += static_cast<char>(c);
    } else {
      constexpr char kHex[] = "0123456789ABCDEF";
      uri += '%';
      uri += kHex[c >> 4];
      uri += kHex[c & 15];
    }
  }
  return uri + "?immutable=1";
}

}  // namespace

Database::Database(const std::filesystem::path& path, Mode mode) {
  const int flags = mode == Mode::read_write_create ? SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE
                    : mode == Mode::read_only       ? SQLITE_OPEN_READONLY
                                                    : SQLITE_OPEN_READONLY | SQLITE_OPEN_URI;
  const std::string name = mode == Mode::read_only_unchanging ? immutable_uri(path) : path.string();
  const int rc = sqlite3_open_v2(name.c_str(), &db_, flags | SQLITE_OPEN_NOMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    if (refused_by_the_machine(rc)) {
      throw util::EnvironmentError("cannot open " + path.string() + ": " + message);
    }
    throw SqliteError("cannot open " + path.string() + ": " + message);
  }
  sqlite3_busy_timeout(db_, 10000);
  sqlite3_extended_result_codes(db_, 1);
}

Database::Database(Database&& other) noexcept : db_(std::exchange(other.db_, nullptr)) {}

Database::~Database() {
  sqlite3_close_v2(db_);
}

void Database::execute(std::string_view sql) {
  char* error = nullptr;
  const std::string text(sql);
  const int rc = sqlite3_exec(db_, text.c_str(), nullptr, nullptr, &error);
  if (rc != SQLITE_OK) {
    const std::string message = error ? error : sqlite3_errstr(rc);
    sqlite3_free(error);
    if (refused_by_the_machine(rc)) {
      throw util::EnvironmentError(refusal(db_, rc, "cannot write the database", message));
    }
    throw SqliteError(message);
  }
}

Statement Database::prepare(std::string_view sql) {
  return Statement(db_, sql);
}

Statement Database::prepare_one_read_only(std::string_view sql) {
  sqlite3_stmt* first = nullptr;
  const char* tail = nullptr;
  check(db_, sqlite3_prepare_v2(db_, sql.data(), static_cast<int>(sql.size()), &first, &tail),
        "cannot prepare SQL");
  if (first == nullptr) throw SqliteError("empty SQL statement");
  const bool read_only = sqlite3_stmt_readonly(first) != 0;
  sqlite3_finalize(first);
  const std::string_view rest(tail, static_cast<std::size_t>(sql.data() + sql.size() - tail));
  sqlite3_stmt* second = nullptr;
  const int rc =
      sqlite3_prepare_v2(db_, rest.data(), static_cast<int>(rest.size()), &second, nullptr);
  sqlite3_finalize(second);
  if (rc != SQLITE_OK || second != nullptr) {
    throw SqliteError("one statement at a time: more SQL follows the first (\"" +
                      std::string(rest.substr(rest.find_first_not_of(" \t\r\n"), 40)) + "\")");
  }
  if (!read_only) {
    throw SqliteError(
        "only statements that read are run (SELECT, WITH ... SELECT, EXPLAIN, reading PRAGMAs); "
        "this one would write");
  }
  return Statement(db_, sql.substr(0, static_cast<std::size_t>(tail - sql.data())));
}

std::int64_t Database::last_insert_rowid() const {
  return sqlite3_last_insert_rowid(db_);
}

int Database::user_version() {
  Statement s = prepare("PRAGMA user_version");
  s.step();
  return static_cast<int>(s.column_int(0));
}

Statement::Statement(sqlite3* db, std::string_view sql) : db_(db) {
  check(db_,
        sqlite3_prepare_v2(db_, sql.data(), static_cast<int>(sql.size()), &statement_, nullptr),
        "cannot prepare SQL");
  if (statement_ == nullptr) throw SqliteError("empty SQL statement");
}

Statement::Statement(Statement&& other) noexcept
    : db_(other.db_), statement_(std::exchange(other.statement_, nullptr)) {}

Statement::~Statement() {
  sqlite3_finalize(statement_);
}

Statement& Statement::bind(int index, std::int64_t value) {
  check(db_, sqlite3_bind_int64(statement_, index, value), "bind");
  return *this;
}

Statement& Statement::bind(int index, double value) {
  check(db_, sqlite3_bind_double(statement_, index, value), "bind");
  return *this;
}

Statement& Statement::bind(int index, std::string_view value) {
  check(db_,
        sqlite3_bind_text(statement_, index, value.data(), static_cast<int>(value.size()),
                          SQLITE_TRANSIENT),
        "bind");
  return *this;
}

Statement& Statement::bind_null(int index) {
  check(db_, sqlite3_bind_null(statement_, index), "bind");
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(statement_);
  check(db_, rc, "SQL");
  return rc == SQLITE_ROW;
}

void Statement::run() {
  while (step()) {
  }
  reset();
}

void Statement::reset() {
  sqlite3_reset(statement_);
  sqlite3_clear_bindings(statement_);
}

std::vector<std::string> Statement::parameter_names() const {
  std::vector<std::string> names;
  for (int i = 1; i <= sqlite3_bind_parameter_count(statement_); ++i) {
    const char* name = sqlite3_bind_parameter_name(statement_, i);
    if (name != nullptr) names.emplace_back(name);
  }
  return names;
}

int Statement::parameter_index(const std::string& name) const {
  return sqlite3_bind_parameter_index(statement_, name.c_str());
}

int Statement::column_count() const {
  return sqlite3_column_count(statement_);
}

std::string Statement::column_name(int index) const {
  return sqlite3_column_name(statement_, index);
}

bool Statement::is_null(int index) const {
  return sqlite3_column_type(statement_, index) == SQLITE_NULL;
}

int Statement::column_type(int index) const {
  return sqlite3_column_type(statement_, index);
}

std::int64_t Statement::column_int(int index) const {
  return sqlite3_column_int64(statement_, index);
}

double Statement::column_double(int index) const {
  return sqlite3_column_double(statement_, index);
}

std::string Statement::column_text(int index) const {
  const auto* text = sqlite3_column_text(statement_, index);
  return text ? std::string(reinterpret_cast<const char*>(text)) : std::string();
}

Transaction::Transaction(Database& db) : db_(db) {
  db_.execute("BEGIN IMMEDIATE");
}

Transaction::~Transaction() {
  if (done_) return;
  try {
    db_.execute("ROLLBACK");
  } catch (...) {
    // Nothing useful to do in a destructor; SQLite rolls back on close anyway.
  }
}

void Transaction::commit() {
  db_.execute("COMMIT");
  done_ = true;
}

std::string sqlite_version() {
  return sqlite3_libversion();
}

}  // namespace gsx::store
