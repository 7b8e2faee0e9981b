#pragma once
// A thin RAII layer over the SQLite C API for the project database: one connection, prepared
// statements, and transactions that roll back unless committed. Errors come back as Result with
// SQLite's own message prefixed by what we were doing.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/core/Result.h"

struct sqlite3;
struct sqlite3_stmt;

namespace lps {

class SqliteStatement;

class SqliteConnection {
 public:
  // Opens (and with `create`, creates) the file. `busy_timeout_ms`: how long a write waits for
  // another process's write to finish before failing with "locked".
  static Result<SqliteConnection> open(const std::string& path, bool create, int busy_timeout_ms);

  SqliteConnection(SqliteConnection&&) noexcept;
  SqliteConnection& operator=(SqliteConnection&&) noexcept;
  ~SqliteConnection();

  // Runs one or more statements without results.
  Status exec(const std::string& sql, const std::string& what);
  Result<SqliteStatement> prepare(const std::string& sql) const;
  // A single integer result (PRAGMA user_version, COUNT(*), ...).
  Result<int64_t> queryInt(const std::string& sql, const std::string& what) const;
  int64_t lastInsertRowId() const;

  const std::string& path() const { return path_; }
  // A message for the last failure: the file, what we did, SQLite's words, and a hint.
  Error lastError(const std::string& what) const;

 private:
  SqliteConnection(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
  sqlite3* db_ = nullptr;
  std::string path_;
  friend class SqliteStatement;
};

class SqliteStatement {
 public:
  SqliteStatement(SqliteStatement&&) noexcept;
  SqliteStatement& operator=(SqliteStatement&&) noexcept;
  ~SqliteStatement();

  // Parameters are numbered from 1, as in SQLite.
  SqliteStatement& bind(int index, const std::string& text);
  SqliteStatement& bind(int index, int64_t value);
  SqliteStatement& bind(int index, double value);
  SqliteStatement& bindNull(int index);
  SqliteStatement& bindBlob(int index, const std::vector<uint8_t>& bytes);
  SqliteStatement& bind(int index, const std::optional<std::string>& text);

  // True while a row is available; an error on failure.
  Result<bool> step(const std::string& what);
  // Steps to the end (for INSERT / UPDATE).
  Status run(const std::string& what);

  std::string text(int column) const;
  std::optional<std::string> optionalText(int column) const;
  int64_t integer(int column) const;
  double real(int column) const;
  std::vector<uint8_t> blob(int column) const;
  bool isNull(int column) const;

 private:
  SqliteStatement(const SqliteConnection* connection, sqlite3_stmt* statement)
      : connection_(connection), statement_(statement) {}
  const SqliteConnection* connection_ = nullptr;
  sqlite3_stmt* statement_ = nullptr;
  friend class SqliteConnection;
};

// BEGIN IMMEDIATE on construction (the write lock is taken up front, so two writers never
// deadlock half way), ROLLBACK on destruction unless commit() succeeded.
class SqliteTransaction {
 public:
  static Result<std::unique_ptr<SqliteTransaction>> begin(SqliteConnection& connection,
                                                          const std::string& what);
  ~SqliteTransaction();
  Status commit();

 private:
  SqliteTransaction(SqliteConnection& connection, std::string what)
      : connection_(connection), what_(std::move(what)) {}
  SqliteConnection& connection_;
  std::string what_;
  bool open_ = true;
};

}  // namespace lps
