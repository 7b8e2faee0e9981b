#include "model/workflow/ProjectSchema.h"

namespace lps {

const std::vector<std::string>& projectSchemaMigrations() {
  static const std::vector<std::string> migrations = {
      // 0 -> 1: review state, comments, history.
      "CREATE TABLE scans ("
      "  scan TEXT PRIMARY KEY,"
      "  state TEXT NOT NULL DEFAULT 'todo',"
      "  assignee TEXT,"
      "  reviewer TEXT,"
      "  seconds_spent REAL NOT NULL DEFAULT 0,"
      "  updated_ms INTEGER NOT NULL DEFAULT 0);"
      "CREATE TABLE comments ("
      "  id INTEGER PRIMARY KEY,"
      "  scan TEXT NOT NULL,"
      "  author TEXT NOT NULL,"
      "  text TEXT NOT NULL,"
      "  created_ms INTEGER NOT NULL,"
      "  points BLOB,"
      "  camera TEXT);"
      "CREATE INDEX comments_by_scan ON comments(scan);"
      "CREATE TABLE events ("
      "  id INTEGER PRIMARY KEY,"
      "  scan TEXT NOT NULL,"
      "  user TEXT NOT NULL,"
      "  action TEXT NOT NULL,"
      "  detail TEXT NOT NULL,"
      "  at_ms INTEGER NOT NULL);"
      "CREATE INDEX events_by_scan ON events(scan);",
      // 1 -> 2: scan locks (two annotators, one dataset).
      "CREATE TABLE locks ("
      "  scan TEXT PRIMARY KEY,"
      "  user TEXT NOT NULL,"
      "  host TEXT NOT NULL,"
      "  pid INTEGER NOT NULL,"
      "  acquired_ms INTEGER NOT NULL,"
      "  heartbeat_ms INTEGER NOT NULL);",
  };
  return migrations;
}

Status migrateProjectSchema(SqliteConnection& connection) {
  const auto& migrations = projectSchemaMigrations();
  const int newest = static_cast<int>(migrations.size());
  auto version = connection.queryInt("PRAGMA user_version", "cannot read the schema version");
  if (!version) return version.error();
  if (*version > newest) {
    return badInput(connection.path() + ": the project database has schema version " +
                    std::to_string(*version) + ", newer than this LPS Studio reads (" +
                    std::to_string(newest) +
                    "); update LPS Studio, or pass another database with --db");
  }
  for (int v = static_cast<int>(*version); v < newest; ++v) {
    const std::string what = "cannot migrate the schema from version " + std::to_string(v) +
                             " to " + std::to_string(v + 1);
    auto transaction = SqliteTransaction::begin(connection, what);
    if (!transaction) return transaction.error();
    // Another process may have migrated while we waited for the write lock.
    auto now = connection.queryInt("PRAGMA user_version", what);
    if (!now) return now.error();
    if (*now > v) continue;
    if (auto s = connection.exec(migrations[v], what); !s) return s;
    if (auto s = connection.exec("PRAGMA user_version = " + std::to_string(v + 1), what); !s) {
      return s;
    }
    if (auto s = (*transaction)->commit(); !s) return s;
  }
  return Status::ok();
}

}  // namespace lps
