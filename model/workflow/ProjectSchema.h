#pragma once
// The project database's schema as a list of migrations: migration i moves a file from schema
// version i to i + 1 (PRAGMA user_version). A new column or table is a new migration at the end;
// released migrations never change.

#include <string>
#include <vector>

#include "model/core/Result.h"
#include "model/workflow/SqliteConnection.h"

namespace lps {

const std::vector<std::string>& projectSchemaMigrations();

// Brings the file to the newest version, each step in its own transaction. Fails (and changes
// nothing) when the file is of a newer version than this build knows.
Status migrateProjectSchema(SqliteConnection& connection);

}  // namespace lps
