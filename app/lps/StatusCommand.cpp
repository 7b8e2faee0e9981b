// `lps status`: review progress of a dataset from its project database (model/workflow):
// per sequence and per person, every scan with its state, assignee, reviewer and comments
// (--json), the scan locks of the annotators editing now, and changes: --set SCAN STATE
// [--comment], --assign SCAN NAME, --review-by SCAN NAME, --unlock SCAN (a stale lock only).
// The label files are only listed, never opened for writing.

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "app/lps/CliSupport.h"
#include "app/lps/Subcommands.h"
#include "model/io/SemanticKittiDataset.h"
#include "model/workflow/ProjectDatabase.h"
#include "model/workflow/ScanLockList.h"
#include "model/workflow/ScanLocks.h"
#include "model/workflow/UserIdentity.h"

namespace lps::cli {
namespace {

struct StatusOptions {
  std::string dataset;
  std::string db_path;
  std::vector<std::string> set;        // SCAN STATE
  std::vector<std::string> assign;     // SCAN NAME
  std::vector<std::string> review_by;  // SCAN NAME
  std::string comment;
  std::string unlock;  // SCAN
  double stale_after_s = kDefaultStaleLockMs / 1000.0;
  std::string user;
  std::string role = "annotator";
  bool json = false;
};

std::string scanId(const ScanEntry& e) { return e.sequence + "/" + e.frame; }

nlohmann::json optionalJson(const std::optional<std::string>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json commentJson(const ScanComment& c) {
  nlohmann::json camera = nullptr;
  if (c.camera) {
    camera = {{"position", c.camera->position},
              {"focal_point", c.camera->focal_point},
              {"view_up", c.camera->view_up}};
  }
  return {{"author", c.author},
          {"text", c.text},
          {"created_ms", c.created_ms},
          {"points", c.points},
          {"camera", camera}};
}

// Counts per state (every state present, zeros included) plus extra fields.
nlohmann::json stateCounts(const std::vector<const ScanReview*>& scans) {
  nlohmann::json j = nlohmann::json::object();
  for (ReviewState s : allReviewStates()) j[reviewStateName(s)] = 0;
  for (const ScanReview* r : scans)
    j[reviewStateName(r->state)] = j[reviewStateName(r->state)].get<int>() + 1;
  return j;
}

void printCounts(std::ostream& out, const nlohmann::json& counts) {
  for (ReviewState s : allReviewStates()) {
    const int n = counts[reviewStateName(s)];
    if (n) out << "  " << reviewStateName(s) << " " << n;
  }
}

int64_t staleAfterMs(const StatusOptions& o) {
  return static_cast<int64_t>(o.stale_after_s * 1000.0);
}

// `stale`: a studio would take the lock over now (acquire's rule: silent for longer than the
// timeout, or its process on this host has ended).
nlohmann::json lockJson(const ScanLock& lock, int64_t now_ms, bool stale) {
  const int64_t silent_ms = now_ms - lock.heartbeat_ms;
  return {{"user", lock.owner.user},
          {"host", lock.owner.host},
          {"pid", lock.owner.pid},
          {"acquired_ms", lock.acquired_ms},
          {"heartbeat_ms", lock.heartbeat_ms},
          {"silent_s", silent_ms / 1000.0},
          {"stale", stale}};
}

// Clears the lock of a scan whose holder went silent or whose process ended, the way a second
// studio would take it over (recorded in the history), and lets go at once. A live lock stays.
Status unlockScan(ProjectDatabase& db, const std::string& scan, const UserIdentity& me,
                  int64_t stale_after_ms) {
  auto attempt = acquireScanLock(db, scan, me, stale_after_ms);
  if (!attempt) return attempt.status();
  if (!attempt->acquired) {
    const ScanLock& holder = *attempt->holder;
    return badInput(scan + " is locked by " + describeLockOwner(holder.owner) +
                    ", whose last heartbeat was " +
                    std::to_string((db.now() - holder.heartbeat_ms) / 1000) +
                    " s ago: a live lock is not cleared (it goes stale after " +
                    std::to_string(stale_after_ms / 1000) + " s of silence)");
  }
  if (auto released = releaseScanLock(db, scan, me); !released) return released;
  if (attempt->taken_over) {
    std::cerr << scan << ": cleared the lock of " << describeLockOwner(attempt->taken_over->owner)
              << " (" << attempt->takeover_reason << ")\n";
  } else {
    std::cerr << scan << ": was not locked\n";
  }
  return Status::ok();
}

Status applyChanges(const StatusOptions& o, const std::set<std::string>& known_scans) {
  auto role = projectRoleFromName(o.role);
  if (!role) return badInput("--role must be annotator or reviewer, not '" + o.role + "'");
  const std::vector<std::string> unlock =
      o.unlock.empty() ? std::vector<std::string>() : std::vector<std::string>{o.unlock};
  for (const auto* pair : {&o.set, &o.assign, &o.review_by, &unlock}) {
    if (!pair->empty() && !known_scans.count(pair->front())) {
      return badInput(pair->front() + ": no such scan in " + o.dataset +
                      " (scans are named SEQUENCE/FRAME, e.g. 00/000042)");
    }
  }
  std::optional<ReviewState> state;
  if (!o.set.empty()) {
    state = reviewStateFromName(o.set[1]);
    if (!state) {
      return badInput("'" + o.set[1] +
                      "' is not a state (todo, in_progress, labelled, in_review, approved, "
                      "rejected)");
    }
  }
  if (!o.comment.empty() && o.set.empty()) return badInput("--comment goes with --set");
  auto db = ProjectDatabase::open(o.db_path);
  if (!db) return db.error();
  const std::string user = o.user.empty() ? systemUserName() : o.user;
  if (!o.unlock.empty()) {
    if (auto s = unlockScan(*db, o.unlock, currentIdentity(user), staleAfterMs(o)); !s) return s;
  }
  if (!o.assign.empty()) {
    if (auto s = db->setAssignee(o.assign[0], o.assign[1], user); !s) return s;
  }
  if (!o.review_by.empty()) {
    if (auto s = db->setReviewer(o.review_by[0], o.review_by[1], user); !s) return s;
  }
  if (state) {
    const auto before = db->review(o.set[0]);
    if (!before) return before.error();
    if (auto s = db->setState(o.set[0], *state, user, *role, o.comment); !s) return s;
    std::cerr << o.set[0] << ": " << reviewStateName(before->state) << " -> "
              << reviewStateName(*state) << " (" << user << ")\n";
  }
  return Status::ok();
}

int runStatus(StatusOptions o) {
  auto dataset = SemanticKittiDataset::open(o.dataset);
  if (!dataset) return fail(dataset.error());
  if (o.db_path.empty()) o.db_path = ProjectDatabase::defaultPath(dataset->root());
  const std::vector<ScanEntry> entries = dataset->allScans();
  std::set<std::string> known;
  for (const auto& e : entries) known.insert(scanId(e));

  const bool changes =
      !o.set.empty() || !o.assign.empty() || !o.review_by.empty() || !o.unlock.empty();
  if (changes) {
    if (auto s = applyChanges(o, known); !s) return fail(s.error());
  } else if (!o.comment.empty()) {
    return fail(badInput("--comment goes with --set"));
  }

  // Every scan of the dataset, "to do" unless the database says otherwise.
  std::map<std::string, ScanReview> reviews;
  for (const auto& id : known) reviews[id].scan = id;
  std::map<std::string, std::vector<ScanComment>> comments;
  std::map<std::string, nlohmann::json> locks;
  std::error_code ec;
  const bool have_db = std::filesystem::exists(o.db_path, ec);
  if (have_db) {
    auto db = ProjectDatabase::open(o.db_path, ProjectDatabaseOptions().createIfMissing(false));
    if (!db) return fail(db.error());
    auto rows = db->reviews();
    if (!rows) return fail(rows.error());
    for (const auto& r : *rows) {
      if (!known.count(r.scan)) {
        warn(o.db_path + ": scan " + r.scan + " is in the database but not in the dataset");
        continue;
      }
      reviews[r.scan] = r;
      auto c = db->comments(r.scan);
      if (!c) return fail(c.error());
      comments[r.scan] = std::move(*c);
    }
    auto held = allScanLocks(*db);
    if (!held) return fail(held.error());
    const UserIdentity me = currentIdentity(o.user);
    for (const ScanLock& lock : *held) {
      if (!known.count(lock.scan)) continue;
      auto live = liveScanLockHolder(*db, lock.scan, me, staleAfterMs(o));
      if (!live) return fail(live.error());
      locks[lock.scan] = lockJson(lock, db->now(), !live->has_value());
    }
  } else {
    warn(o.db_path + ": no project database yet, every scan is to do (--set creates it)");
  }

  std::map<std::string, std::vector<const ScanReview*>> by_sequence, by_person;
  std::map<std::string, double> seconds_by_person;
  for (const auto& [id, r] : reviews) {
    by_sequence[id.substr(0, id.find('/'))].push_back(&r);
    const std::string person = r.assignee.value_or("");
    by_person[person].push_back(&r);
    seconds_by_person[person] += r.seconds_spent;
  }

  if (o.json) {
    nlohmann::json scans = nlohmann::json::array();
    for (const auto& [id, r] : reviews) {
      nlohmann::json c = nlohmann::json::array();
      for (const auto& comment : comments[id]) c.push_back(commentJson(comment));
      scans.push_back({{"scan", id},
                       {"status", reviewStateName(r.state)},
                       {"assignee", optionalJson(r.assignee)},
                       {"reviewer", optionalJson(r.reviewer)},
                       {"seconds_spent", r.seconds_spent},
                       {"comments", c},
                       {"lock", locks.count(id) ? locks[id] : nlohmann::json(nullptr)}});
    }
    nlohmann::json sequences = nlohmann::json::object(), people = nlohmann::json::object();
    for (const auto& [name, list] : by_sequence) {
      sequences[name] = stateCounts(list);
      sequences[name]["scans"] = list.size();
    }
    for (const auto& [name, list] : by_person) {
      if (name.empty()) continue;
      people[name] = stateCounts(list);
      people[name]["assigned"] = list.size();
      people[name]["seconds_spent"] = seconds_by_person[name];
    }
    std::cout << nlohmann::json{{"database", o.db_path},
                                {"database_exists", have_db || changes},
                                {"scans", scans},
                                {"sequences", sequences},
                                {"people", people}}
                     .dump(2)
              << "\n";
    return kSuccess;
  }
  std::cout << "database " << o.db_path << "\n";
  for (const auto& [scan, lock] : locks) {
    std::cout << "locked " << scan << " by " << lock["user"].get<std::string>() << " on "
              << lock["host"].get<std::string>() << " (pid " << lock["pid"] << "), heartbeat "
              << std::fixed << std::setprecision(0) << lock["silent_s"].get<double>() << " s ago"
              << (lock["stale"].get<bool>() ? " (stale: --unlock clears it)" : "") << "\n";
  }
  for (const auto& [name, list] : by_sequence) {
    const auto counts = stateCounts(list);
    const int approved = counts["approved"];
    std::cout << "sequence " << name << "  " << list.size() << " scans";
    printCounts(std::cout, counts);
    std::cout << "  (" << std::fixed << std::setprecision(0)
              << 100.0 * approved / static_cast<double>(list.size()) << "% approved)\n";
  }
  for (const auto& [name, list] : by_person) {
    std::cout << "person " << (name.empty() ? "(unassigned)" : name) << "  " << list.size()
              << " scans";
    printCounts(std::cout, stateCounts(list));
    std::cout << "  " << std::fixed << std::setprecision(1) << seconds_by_person[name] / 60.0
              << " min editing\n";
  }
  return kSuccess;
}

}  // namespace

void addStatusCommand(CLI::App& app, Runner& run) {
  const auto [cmd, options] = addSubcommand<StatusOptions>(
      app, run, "status",
      "Review progress from the project database (DATASET/lps-project.sqlite): per sequence "
      "and per person, and changes of state, assignee and reviewer. Annotators set todo, "
      "in_progress, labelled, in_review; reviewers any state, and only they approved/rejected",
      runStatus);
  cmd->add_option("dataset", options->dataset,
                  "DATASET with sequences/NN/velodyne/ (or one sequence folder)")
      ->required();
  cmd->add_option("--db", options->db_path,
                  "Project database (default: DATASET/lps-project.sqlite)");
  cmd->add_option("--set", options->set, "SCAN STATE: move SCAN (e.g. 00/000042) to STATE")
      ->expected(2);
  cmd->add_option("--comment", options->comment, "A comment stored with the --set change");
  cmd->add_option("--assign", options->assign, "SCAN NAME: make NAME the annotator of SCAN")
      ->expected(2);
  cmd->add_option("--review-by", options->review_by,
                  "SCAN NAME: make NAME the reviewer of SCAN (then only NAME approves/rejects it)")
      ->expected(2);
  cmd->add_option("--unlock", options->unlock,
                  "SCAN: clear a stale lock (its holder silent for --stale-after, or its process "
                  "ended); a live lock is refused");
  cmd->add_option("--stale-after", options->stale_after_s,
                  "Seconds of silence after which a lock is stale")
      ->capture_default_str();
  cmd->add_option("--user", options->user, "Who makes the change (default: $LPS_USER or $USER)");
  cmd->add_option("--role", options->role, "annotator or reviewer")->capture_default_str();
  cmd->add_flag("--json", options->json,
                "Print one JSON object: `scans` (scan, status, assignee, reviewer, "
                "seconds_spent, comments, lock), `sequences` and `people` (counts per state)");
}

}  // namespace lps::cli

LPS_SUBCOMMAND(lps::cli::addStatusCommand);
