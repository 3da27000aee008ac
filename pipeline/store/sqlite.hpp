#pragma once
// RAII over SQLite: a move-only connection and prepared statements, a transaction that rolls back
// unless committed, and one check for every return code. sqlite3.h stays out of this header.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace gsx::store {

class SqliteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Statement;

class Database {
 public:
  // read_only_unchanging: nobody writes the file while it is open (no gsx run owns the workdir),
  // so SQLite may read it as immutable: no -wal or -shm is created, read-only media work.
  enum class Mode { read_only, read_only_unchanging, read_write_create };
  Database(const std::filesystem::path& path, Mode mode);
  Database(Database&& other) noexcept;
  Database& operator=(Database&&) = delete;
  Database(const Database&) = delete;
  ~Database();

  void execute(std::string_view sql);  // one or more statements without results
  Statement prepare(std::string_view sql);
  // A statement given by a user: exactly one (throws if more SQL follows the first), read-only.
  Statement prepare_one_read_only(std::string_view sql);
  std::int64_t last_insert_rowid() const;
  int user_version();
  sqlite3* handle() const { return db_; }

 private:
  sqlite3* db_ = nullptr;
};

class Statement {
 public:
  Statement(sqlite3* db, std::string_view sql);
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&&) = delete;
  Statement(const Statement&) = delete;
  ~Statement();

  // Binds by 1-based position; std::nullopt binds NULL.
  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
  Statement& bind(int index, double value);
  Statement& bind(int index, std::string_view value);
  Statement& bind(int index, const char* value) { return bind(index, std::string_view(value)); }
  Statement& bind(int index, const std::string& value) {
    return bind(index, std::string_view(value));
  }
  Statement& bind_null(int index);
  // The statement's named parameters (":run", "@x", "$y" as written; ?NNN and ? have none), in
  // index order; parameter_index gives a name's 1-based index, 0 when the SQL has no such name.
  std::vector<std::string> parameter_names() const;
  int parameter_index(const std::string& name) const;
  template <class T>
  Statement& bind(int index, const std::optional<T>& value) {
    return value ? bind(index, *value) : bind_null(index);
  }

  // Advances to the next row; false when done.
  bool step();
  // Runs a statement without results to completion and resets it for the next binding.
  void run();
  void reset();

  int column_count() const;
  std::string column_name(int index) const;
  bool is_null(int index) const;
  // SQLite's fundamental type of a column in the current row: 1 int, 2 float, 3 text, 4 blob, 5
  // null.
  int column_type(int index) const;
  std::int64_t column_int(int index) const;
  double column_double(int index) const;
  std::string column_text(int index) const;

 private:
  sqlite3* db_ = nullptr;
  sqlite3_stmt* statement_ = nullptr;
};

// BEGIN IMMEDIATE on construction; ROLLBACK in the destructor unless commit() was called.
class Transaction {
 public:
  explicit Transaction(Database& db);
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  ~Transaction();
  void commit();

 private:
  Database& db_;
  bool done_ = false;
};

std::string sqlite_version();

}  // namespace gsx::store
