#include "model/workflow/ProjectDatabase.h"

#include <cstring>
#include <filesystem>
#include <sstream>

#include "model/workflow/ProjectSchema.h"

namespace lps {
namespace {

std::vector<uint8_t> encodePoints(const std::vector<uint32_t>& points) {
  std::vector<uint8_t> bytes(points.size() * sizeof(uint32_t));
  if (!points.empty()) std::memcpy(bytes.data(), points.data(), bytes.size());
  return bytes;
}

std::vector<uint32_t> decodePoints(const std::vector<uint8_t>& bytes) {
  std::vector<uint32_t> points(bytes.size() / sizeof(uint32_t));
  if (!points.empty()) std::memcpy(points.data(), bytes.data(), points.size() * sizeof(uint32_t));
  return points;
}

// Nine numbers separated by spaces, exact to the last bit (max_digits10).
std::string encodeCamera(const CameraPose& c) {
  std::ostringstream out;
  out.precision(17);
  for (const auto* v : {&c.position, &c.focal_point, &c.view_up}) {
    for (double x : *v) out << x << ' ';
  }
  return out.str();
}

std::optional<CameraPose> decodeCamera(const std::optional<std::string>& text) {
  if (!text) return std::nullopt;
  std::istringstream in(*text);
  CameraPose c;
  for (auto* v : {&c.position, &c.focal_point, &c.view_up}) {
    for (double& x : *v) {
      if (!(in >> x)) return std::nullopt;
    }
  }
  return c;
}

ScanReview reviewFromRow(const SqliteStatement& row) {
  ScanReview r;
  r.scan = row.text(0);
  r.state = reviewStateFromName(row.text(1)).value_or(ReviewState::kToDo);
  r.assignee = row.optionalText(2);
  r.reviewer = row.optionalText(3);
  r.seconds_spent = row.real(4);
  r.updated_ms = row.integer(5);
  return r;
}

// Each statement lives in its own function: an unfinished one keeps a read transaction open,
// and the journal mode cannot change inside a transaction.
Status quickCheck(SqliteConnection& connection) {
  auto check = connection.prepare("PRAGMA quick_check");
  if (!check) return check.error();
  auto row = check->step("cannot read the project database");
  if (!row) return row.error();
  if (*row && check->text(0) != "ok") {
    return badInput(connection.path() + ": the project database is damaged (" + check->text(0) +
                    "); restore a backup or move it away to start a new one; the label files "
                    "are not affected");
  }
  return Status::ok();
}

Status switchToWal(SqliteConnection& connection) {
  auto mode = connection.prepare("PRAGMA journal_mode=WAL");
  if (!mode) return mode.error();
  auto row = mode->step("cannot switch to WAL mode");
  if (!row) return row.error();
  return Status::ok();
}

constexpr const char* kReviewColumns =
    "SELECT scan, state, assignee, reviewer, seconds_spent, updated_ms FROM scans";

}  // namespace

std::string ProjectDatabase::defaultPath(const std::string& dataset_root) {
  return (std::filesystem::path(dataset_root) / kDefaultFileName).string();
}

Result<ProjectDatabase> ProjectDatabase::open(const std::string& path,
                                              ProjectDatabaseOptions options) {
  std::error_code ec;
  if (!options.create && !std::filesystem::exists(path, ec)) {
    return badInput(path +
                    ": no project database here (it is created by `lps status --set` or "
                    "the first review action in LPS Studio; pass another one with --db)");
  }
  auto connection = SqliteConnection::open(path, options.create, options.busy_timeout_ms);
  if (!connection) return connection.error();
  // The first read notices a file that is not SQLite at all; quick_check damaged pages.
  if (auto s = quickCheck(*connection); !s) return s.error();
  if (auto s = migrateProjectSchema(*connection); !s) return s.error();
  // WAL: readers never wait for the writer, and a killed writer leaves the last commit intact.
  if (auto s = switchToWal(*connection); !s) return s.error();
  if (auto s = connection->exec("PRAGMA synchronous=NORMAL; PRAGMA foreign_keys=ON",
                                "cannot set the database options");
      !s) {
    return s.error();
  }
  return ProjectDatabase(std::move(*connection), std::move(options.clock));
}

Result<ScanReview> ProjectDatabase::review(const std::string& scan) const {
  auto statement = connection_.prepare(std::string(kReviewColumns) + " WHERE scan = ?");
  if (!statement) return statement.error();
  statement->bind(1, scan);
  auto row = statement->step("cannot read scan " + scan);
  if (!row) return row.error();
  if (!*row) {
    ScanReview fresh;
    fresh.scan = scan;
    return fresh;
  }
  return reviewFromRow(*statement);
}

Result<std::vector<ScanReview>> ProjectDatabase::reviews() const {
  auto statement = connection_.prepare(std::string(kReviewColumns) + " ORDER BY scan");
  if (!statement) return statement.error();
  std::vector<ScanReview> all;
  for (;;) {
    auto row = statement->step("cannot read the scans");
    if (!row) return row.error();
    if (!*row) return all;
    all.push_back(reviewFromRow(*statement));
  }
}

Status ProjectDatabase::ensureScanRow(const std::string& scan) {
  auto statement = connection_.prepare("INSERT OR IGNORE INTO scans(scan) VALUES (?)");
  if (!statement) return statement.error();
  return statement->bind(1, scan).run("cannot add scan " + scan);
}

Status ProjectDatabase::recordEvent(const std::string& scan, const std::string& user,
                                    const std::string& action, const std::string& detail) {
  auto statement = connection_.prepare(
      "INSERT INTO events(scan, user, action, detail, at_ms) VALUES (?, ?, ?, ?, ?)");
  if (!statement) return statement.error();
  return statement->bind(1, scan).bind(2, user).bind(3, action).bind(4, detail).bind(5, now()).run(
      "cannot record the event for " + scan);
}

Result<int64_t> ProjectDatabase::insertComment(const ScanComment& c) {
  auto statement = connection_.prepare(
      "INSERT INTO comments(scan, author, text, created_ms, points, camera) "
      "VALUES (?, ?, ?, ?, ?, ?)");
  if (!statement) return statement.error();
  statement->bind(1, c.scan).bind(2, c.author).bind(3, c.text).bind(4, now());
  statement->bindBlob(5, encodePoints(c.points));
  if (c.camera) {
    statement->bind(6, encodeCamera(*c.camera));
  } else {
    statement->bindNull(6);
  }
  if (auto s = statement->run("cannot add the comment to " + c.scan); !s) return s.error();
  const int64_t id = connection_.lastInsertRowId();
  if (auto s = recordEvent(c.scan, c.author, "comment", c.text); !s) return s.error();
  return id;
}

Status ProjectDatabase::setState(const std::string& scan, ReviewState state,
                                 const std::string& user, ProjectRole role,
                                 const std::string& comment,
                                 const std::vector<uint32_t>& comment_points,
                                 const std::optional<CameraPose>& comment_camera) {
  const std::string what = "cannot set the state of " + scan;
  auto transaction = SqliteTransaction::begin(connection_, what);
  if (!transaction) return transaction.error();
  auto current = review(scan);
  if (!current) return current.error();
  if (auto s = checkTransition(role, current->state, state); !s) {
    return badInput(scan + ": " + s.message());
  }
  const bool verdict = state == ReviewState::kApproved || state == ReviewState::kRejected;
  if (verdict && current->reviewer && *current->reviewer != user) {
    return badInput(scan + ": its reviewer is " + *current->reviewer + ", not " + user);
  }
  if (auto s = ensureScanRow(scan); !s) return s;
  auto update = connection_.prepare("UPDATE scans SET state = ?, updated_ms = ? WHERE scan = ?");
  if (!update) return update.error();
  if (auto s = update->bind(1, std::string(reviewStateName(state)))
                   .bind(2, now())
                   .bind(3, scan)
                   .run(what);
      !s) {
    return s;
  }
  const std::string detail =
      std::string(reviewStateName(current->state)) + " -> " + reviewStateName(state);
  if (auto s = recordEvent(scan, user, "state", detail); !s) return s;
  if (!comment.empty() || !comment_points.empty()) {
    ScanComment c;
    c.scan = scan;
    c.author = user;
    c.text = comment;
    c.points = comment_points;
    c.camera = comment_camera;
    if (auto id = insertComment(c); !id) return id.error();
  }
  return (*transaction)->commit();
}

Status ProjectDatabase::updateColumn(const std::string& scan, const char* column,
                                     const std::optional<std::string>& value,
                                     const std::string& user, const char* action) {
  const std::string what = std::string("cannot set the ") + action + " of " + scan;
  auto transaction = SqliteTransaction::begin(connection_, what);
  if (!transaction) return transaction.error();
  if (auto s = ensureScanRow(scan); !s) return s;
  auto update = connection_.prepare(std::string("UPDATE scans SET ") + column +
                                    " = ?, updated_ms = ? WHERE scan = ?");
  if (!update) return update.error();
  if (auto s = update->bind(1, value).bind(2, now()).bind(3, scan).run(what); !s) return s;
  if (auto s = recordEvent(scan, user, action, value.value_or("")); !s) return s;
  return (*transaction)->commit();
}

Status ProjectDatabase::setAssignee(const std::string& scan,
                                    const std::optional<std::string>& assignee,
                                    const std::string& user) {
  return updateColumn(scan, "assignee", assignee, user, "assignee");
}

Status ProjectDatabase::setReviewer(const std::string& scan,
                                    const std::optional<std::string>& reviewer,
                                    const std::string& user) {
  return updateColumn(scan, "reviewer", reviewer, user, "reviewer");
}

Result<int64_t> ProjectDatabase::addComment(const ScanComment& comment) {
  const std::string what = "cannot add the comment to " + comment.scan;
  auto transaction = SqliteTransaction::begin(connection_, what);
  if (!transaction) return transaction.error();
  if (auto s = ensureScanRow(comment.scan); !s) return s.error();
  auto id = insertComment(comment);
  if (!id) return id.error();
  if (auto s = (*transaction)->commit(); !s) return s.error();
  return id;
}

Result<std::vector<ScanComment>> ProjectDatabase::comments(const std::string& scan) const {
  auto statement = connection_.prepare(
      "SELECT id, scan, author, text, created_ms, points, camera FROM comments WHERE scan = ? "
      "ORDER BY id");
  if (!statement) return statement.error();
  statement->bind(1, scan);
  std::vector<ScanComment> all;
  for (;;) {
    auto row = statement->step("cannot read the comments of " + scan);
    if (!row) return row.error();
    if (!*row) return all;
    ScanComment c;
    c.id = statement->integer(0);
    c.scan = statement->text(1);
    c.author = statement->text(2);
    c.text = statement->text(3);
    c.created_ms = statement->integer(4);
    c.points = decodePoints(statement->blob(5));
    c.camera = decodeCamera(statement->optionalText(6));
    all.push_back(std::move(c));
  }
}

Status ProjectDatabase::addTimeSpent(const std::string& scan, const std::string& user,
                                     double seconds) {
  const std::string what = "cannot add editing time to " + scan;
  auto transaction = SqliteTransaction::begin(connection_, what);
  if (!transaction) return transaction.error();
  if (auto s = ensureScanRow(scan); !s) return s;
  auto update = connection_.prepare(
      "UPDATE scans SET seconds_spent = seconds_spent + ?, updated_ms = ? WHERE scan = ?");
  if (!update) return update.error();
  if (auto s = update->bind(1, seconds).bind(2, now()).bind(3, scan).run(what); !s) return s;
  std::ostringstream detail;
  detail << seconds << " s";
  if (auto s = recordEvent(scan, user, "time", detail.str()); !s) return s;
  return (*transaction)->commit();
}

Result<std::vector<ScanEvent>> ProjectDatabase::events(const std::string& scan) const {
  auto statement = connection_.prepare(
      scan.empty() ? "SELECT id, scan, user, action, detail, at_ms FROM events ORDER BY id"
                   : "SELECT id, scan, user, action, detail, at_ms FROM events WHERE scan = ? "
                     "ORDER BY id");
  if (!statement) return statement.error();
  if (!scan.empty()) statement->bind(1, scan);
  std::vector<ScanEvent> all;
  for (;;) {
    auto row = statement->step("cannot read the history");
    if (!row) return row.error();
    if (!*row) return all;
    all.push_back({statement->integer(0), statement->text(1), statement->text(2),
                   statement->text(3), statement->text(4), statement->integer(5)});
  }
}

}  // namespace lps
