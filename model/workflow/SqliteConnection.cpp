#include "model/workflow/SqliteConnection.h"

#include <sqlite3.h>

#include <cstring>

namespace lps {
namespace {

// What the user can do about the common failures.
std::string hintFor(int code) {
  switch (code & 0xff) {
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
      return " (another process is writing to it; try again, or close the other LPS Studio)";
    case SQLITE_NOTADB:
    case SQLITE_CORRUPT:
      return " (the file is damaged or not a project database; restore a backup or move it away "
             "to start a new one; the label files are not affected)";
    case SQLITE_CANTOPEN:
      return " (check that the folder exists and is writable)";
    case SQLITE_READONLY:
      return " (the file or its folder is read-only)";
    default:
      return "";
  }
}

}  // namespace

Result<SqliteConnection> SqliteConnection::open(const std::string& path, bool create,
                                                int busy_timeout_ms) {
  sqlite3* db = nullptr;
  const int flags = SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0);
  const int rc = sqlite3_open_v2(path.c_str(), &db, flags, nullptr);
  if (rc != SQLITE_OK) {
    std::string message = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
    sqlite3_close(db);
    return badInput(path + ": cannot open the project database: " + message + hintFor(rc));
  }
  sqlite3_extended_result_codes(db, 1);
  sqlite3_busy_timeout(db, busy_timeout_ms);
  return SqliteConnection(db, path);
}

SqliteConnection::SqliteConnection(SqliteConnection&& o) noexcept
    : db_(o.db_), path_(std::move(o.path_)) {
  o.db_ = nullptr;
}

SqliteConnection& SqliteConnection::operator=(SqliteConnection&& o) noexcept {
  if (this != &o) {
    sqlite3_close(db_);
    db_ = o.db_;
    path_ = std::move(o.path_);
    o.db_ = nullptr;
  }
  return *this;
}

SqliteConnection::~SqliteConnection() { sqlite3_close(db_); }

Error SqliteConnection::lastError(const std::string& what) const {
  const int code = sqlite3_extended_errcode(db_);
  return badInput(path_ + ": " + what + ": " + sqlite3_errmsg(db_) + hintFor(code));
}

Status SqliteConnection::exec(const std::string& sql, const std::string& what) {
  char* message = nullptr;
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message);
  sqlite3_free(message);
  if (rc != SQLITE_OK) return lastError(what);
  return Status::ok();
}

Result<SqliteStatement> SqliteConnection::prepare(const std::string& sql) const {
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &statement, nullptr) != SQLITE_OK) {
    return lastError("cannot prepare \"" + sql + "\"");
  }
  return SqliteStatement(this, statement);
}

Result<int64_t> SqliteConnection::queryInt(const std::string& sql, const std::string& what) const {
  auto statement = prepare(sql);
  if (!statement) return statement.error();
  auto row = statement->step(what);
  if (!row) return row.error();
  if (!*row) return internalError(path_ + ": " + what + ": no result");
  return statement->integer(0);
}

int64_t SqliteConnection::lastInsertRowId() const { return sqlite3_last_insert_rowid(db_); }

SqliteStatement::SqliteStatement(SqliteStatement&& o) noexcept
    : connection_(o.connection_), statement_(o.statement_) {
  o.statement_ = nullptr;
}

SqliteStatement& SqliteStatement::operator=(SqliteStatement&& o) noexcept {
  if (this != &o) {
    sqlite3_finalize(statement_);
    connection_ = o.connection_;
    statement_ = o.statement_;
    o.statement_ = nullptr;
  }
  return *this;
}

SqliteStatement::~SqliteStatement() { sqlite3_finalize(statement_); }

SqliteStatement& SqliteStatement::bind(int index, const std::string& text) {
  sqlite3_bind_text(statement_, index, text.data(), static_cast<int>(text.size()),
                    SQLITE_TRANSIENT);
  return *this;
}

SqliteStatement& SqliteStatement::bind(int index, int64_t value) {
  sqlite3_bind_int64(statement_, index, value);
  return *this;
}

SqliteStatement& SqliteStatement::bind(int index, double value) {
  sqlite3_bind_double(statement_, index, value);
  return *this;
}

SqliteStatement& SqliteStatement::bindNull(int index) {
  sqlite3_bind_null(statement_, index);
  return *this;
}

SqliteStatement& SqliteStatement::bindBlob(int index, const std::vector<uint8_t>& bytes) {
  if (bytes.empty()) return bindNull(index);
  sqlite3_bind_blob(statement_, index, bytes.data(), static_cast<int>(bytes.size()),
                    SQLITE_TRANSIENT);
  return *this;
}

SqliteStatement& SqliteStatement::bind(int index, const std::optional<std::string>& text) {
  return text ? bind(index, *text) : bindNull(index);
}

Result<bool> SqliteStatement::step(const std::string& what) {
  const int rc = sqlite3_step(statement_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  return connection_->lastError(what);
}

Status SqliteStatement::run(const std::string& what) {
  for (;;) {
    auto row = step(what);
    if (!row) return row.error();
    if (!*row) return Status::ok();
  }
}

std::string SqliteStatement::text(int column) const {
  const auto* chars = sqlite3_column_text(statement_, column);
  return chars ? std::string(reinterpret_cast<const char*>(chars),
                             static_cast<std::size_t>(sqlite3_column_bytes(statement_, column)))
               : std::string();
}

std::optional<std::string> SqliteStatement::optionalText(int column) const {
  if (isNull(column)) return std::nullopt;
  return text(column);
}

int64_t SqliteStatement::integer(int column) const {
  return sqlite3_column_int64(statement_, column);
}

double SqliteStatement::real(int column) const { return sqlite3_column_double(statement_, column); }

std::vector<uint8_t> SqliteStatement::blob(int column) const {
  const auto* bytes = static_cast<const uint8_t*>(sqlite3_column_blob(statement_, column));
  const int n = sqlite3_column_bytes(statement_, column);
  return bytes ? std::vector<uint8_t>(bytes, bytes + n) : std::vector<uint8_t>();
}

bool SqliteStatement::isNull(int column) const {
  return sqlite3_column_type(statement_, column) == SQLITE_NULL;
}

Result<std::unique_ptr<SqliteTransaction>> SqliteTransaction::begin(SqliteConnection& connection,
                                                                    const std::string& what) {
  if (auto s = connection.exec("BEGIN IMMEDIATE", what); !s) return s.error();
  return std::unique_ptr<SqliteTransaction>(new SqliteTransaction(connection, what));
}

SqliteTransaction::~SqliteTransaction() {
  // A destructor cannot report: a failed ROLLBACK leaves the transaction for SQLite to end when
  // the connection closes, which also rolls it back.
  if (open_) (void)connection_.exec("ROLLBACK", what_);
}

Status SqliteTransaction::commit() {
  auto s = connection_.exec("COMMIT", what_);
  if (s) open_ = false;
  return s;
}

}  // namespace lps
