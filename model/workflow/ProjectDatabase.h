#pragma once
// The project database beside a dataset (lps-project.sqlite): per scan its review state,
// assignee, reviewer, time spent, comments (each may carry a point selection and a camera) and
// an event history, plus the scan locks of model/workflow/ScanLocks.h. SQLite in WAL mode; every
// change is one transaction; the schema carries a version (PRAGMA user_version) and older files
// are migrated on open. The labels on disk are never touched from here.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/core/ChainedSetter.h"
#include "model/core/Result.h"
#include "model/viewing/CameraPresets.h"  // CameraPose: a comment's view
#include "model/workflow/ReviewState.h"
#include "model/workflow/SqliteConnection.h"
#include "model/workflow/WorkflowClock.h"

namespace lps {

struct ScanReview {
  std::string scan;  // "NN/NNNNNN"
  ReviewState state = ReviewState::kToDo;
  std::optional<std::string> assignee;
  std::optional<std::string> reviewer;
  double seconds_spent = 0.0;
  int64_t updated_ms = 0;  // 0: never written
};

struct ScanComment {
  int64_t id = 0;
  std::string scan;
  std::string author;
  std::string text;
  int64_t created_ms = 0;
  std::vector<uint32_t> points;  // a point selection, ascending; may be empty
  std::optional<CameraPose> camera;
};

struct ScanEvent {
  int64_t id = 0;
  std::string scan;
  std::string user;
  std::string action;  // "state", "assignee", "reviewer", "comment", "time", "lock_taken_over"
  std::string detail;
  int64_t at_ms = 0;
};

struct ProjectDatabaseOptions {
  bool create = true;          // false: a missing file is an error
  int busy_timeout_ms = 5000;  // how long a write waits for another process's write
  WorkflowClock clock = systemWorkflowClock();

  LPS_SETTER(createIfMissing, create)
  LPS_SETTER(busyTimeoutMs, busy_timeout_ms)
  LPS_SETTER(withClock, clock)
};

class ProjectDatabase {
 public:
  static constexpr int kSchemaVersion = 2;
  static constexpr const char* kDefaultFileName = "lps-project.sqlite";
  // DATASET/lps-project.sqlite.
  static std::string defaultPath(const std::string& dataset_root);

  // Opens or creates the file, migrates an older schema. Fails with a message that says what to
  // do when the file is missing (and !create), locked, damaged or of a newer schema.
  static Result<ProjectDatabase> open(const std::string& path, ProjectDatabaseOptions options = {});

  const std::string& path() const { return connection_.path(); }
  int64_t now() const { return clock_(); }

  // A scan never written is "to do" with nobody assigned.
  Result<ScanReview> review(const std::string& scan) const;
  // Every scan that has a row, in scan order.
  Result<std::vector<ScanReview>> reviews() const;

  // Moves the scan to `state` (checkTransition; approve/reject also need the assigned reviewer,
  // when there is one), with an optional comment and its point selection and camera, as one
  // transaction with its event.
  Status setState(const std::string& scan, ReviewState state, const std::string& user,
                  ProjectRole role, const std::string& comment = "",
                  const std::vector<uint32_t>& comment_points = {},
                  const std::optional<CameraPose>& comment_camera = std::nullopt);
  Status setAssignee(const std::string& scan, const std::optional<std::string>& assignee,
                     const std::string& user);
  Status setReviewer(const std::string& scan, const std::optional<std::string>& reviewer,
                     const std::string& user);
  // Adds the comment (its id and created_ms are filled in); returns its id.
  Result<int64_t> addComment(const ScanComment& comment);
  Result<std::vector<ScanComment>> comments(const std::string& scan) const;
  // Adds editing time to the scan's total.
  Status addTimeSpent(const std::string& scan, const std::string& user, double seconds);
  // The history of one scan, oldest first; all scans when `scan` is empty.
  Result<std::vector<ScanEvent>> events(const std::string& scan = "") const;

  // For the tables built on this database (scan locks): the connection and an event writer
  // to call inside their own transaction.
  SqliteConnection& connection() { return connection_; }
  const SqliteConnection& connection() const { return connection_; }
  Status recordEvent(const std::string& scan, const std::string& user, const std::string& action,
                     const std::string& detail);

 private:
  ProjectDatabase(SqliteConnection connection, WorkflowClock clock)
      : connection_(std::move(connection)), clock_(std::move(clock)) {}
  Status ensureScanRow(const std::string& scan);
  Status updateColumn(const std::string& scan, const char* column,
                      const std::optional<std::string>& value, const std::string& user,
                      const char* action);
  Result<int64_t> insertComment(const ScanComment& comment);

  SqliteConnection connection_;
  WorkflowClock clock_;
};

}  // namespace lps
