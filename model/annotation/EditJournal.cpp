#include "model/annotation/EditJournal.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <utility>

#include "model/annotation/JournalChecksum.h"
#include "model/io/AtomicFile.h"
#include "model/io/ByteStreams.h"

namespace lps {
namespace fs = std::filesystem;
namespace {

constexpr char kMagic[8] = {'L', 'P', 'S', 'J', 'R', 'N', 'L', '1'};
constexpr uint32_t kVersion = 1;
constexpr std::size_t kChangeBytes = 14;
constexpr uint32_t kMaxPathBytes = 1u << 16;

Error journalError(const std::string& path, const std::string& what) {
  return badInput("autosave journal " + path + ": " + what + " (" + std::strerror(errno) + ")");
}

std::string encodeRecordBody(JournalRecordKind kind, bool merge, const std::string& full_name,
                             const LabelDiff& diff) {
  ByteWriter w;
  w.put(static_cast<uint8_t>(kind));
  w.put(static_cast<uint8_t>(merge ? 1 : 0));
  const std::string name = full_name.substr(0, 0xFFFF);
  w.put(static_cast<uint16_t>(name.size()));
  w.putBytes(name);
  w.put(static_cast<uint32_t>(diff.size()));
  for (const auto& c : diff.changes()) {
    w.put(c.point);
    w.put(c.before);
    w.put(c.after);
    w.put(static_cast<uint8_t>(c.provenance_before));
    w.put(static_cast<uint8_t>(c.provenance_after));
  }
  return std::move(w.bytes());
}

std::string encodeRecord(JournalRecordKind kind, bool merge, const std::string& name,
                         const LabelDiff& diff) {
  const std::string body = encodeRecordBody(kind, merge, name, diff);
  ByteWriter w;
  w.put(static_cast<uint32_t>(body.size()));
  w.putBytes(body);
  w.put(crc32(body.data(), body.size()));
  return std::move(w.bytes());
}

std::string encodeHeader(const JournalHeader& header) {
  ByteWriter w;
  w.putBytes(std::string(kMagic, sizeof(kMagic)));
  w.put(kVersion);
  w.put(header.point_count);
  w.put(header.base_checksum);
  w.put(static_cast<uint32_t>(header.scan_path.size()));
  w.putBytes(header.scan_path);
  w.put(crc32(w.bytes().data(), w.bytes().size()));
  return std::move(w.bytes());
}

// Empty string when the body is well formed, else what is wrong with it.
std::string decodeRecordBody(const std::string& body, uint64_t point_count, JournalRecord& out) {
  ByteReader r(body.data(), body.size());
  uint8_t kind = 0, flags = 0;
  uint16_t name_bytes = 0;
  uint32_t count = 0;
  if (!r.get(kind) || !r.get(flags) || !r.get(name_bytes) || !r.getBytes(name_bytes, out.name) ||
      !r.get(count)) {
    return "record too short";
  }
  if (kind < 1 || kind > 3) return "unknown record kind " + std::to_string(kind);
  if (r.remaining() != static_cast<std::size_t>(count) * kChangeBytes) {
    return "record length does not match its " + std::to_string(count) + " changes";
  }
  out.kind = static_cast<JournalRecordKind>(kind);
  out.merge_with_previous = (flags & 1u) != 0;
  int64_t previous = -1;
  for (uint32_t k = 0; k < count; ++k) {
    PointLabelChange c;
    uint8_t pb = 0, pa = 0;
    r.get(c.point);
    r.get(c.before);
    r.get(c.after);
    r.get(pb);
    r.get(pa);
    if (c.point >= point_count) return "point " + std::to_string(c.point) + " out of range";
    if (static_cast<int64_t>(c.point) <= previous) return "changes not in point order";
    if (!isValidProvenance(pb) || !isValidProvenance(pa)) return "invalid provenance";
    previous = c.point;
    c.provenance_before = static_cast<Provenance>(pb);
    c.provenance_after = static_cast<Provenance>(pa);
    out.diff.add(c);
  }
  return "";
}

}  // namespace

std::string journalPathFor(const std::string& label_path) {
  const fs::path p(label_path);
  return (p.parent_path() / ("." + p.filename().string() + ".journal")).string();
}

EditJournal::EditJournal(std::string path, int fd, uint64_t bytes, const JournalOptions& options)
    : path_(std::move(path)),
      fd_(fd),
      options_(options),
      last_sync_(options_.clock()),
      bytes_(bytes) {}

EditJournal::EditJournal(EditJournal&& other) noexcept { *this = std::move(other); }

EditJournal& EditJournal::operator=(EditJournal&& other) noexcept {
  if (this != &other) {
    close();
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
    options_ = other.options_;
    unsynced_ = other.unsynced_;
    last_sync_ = other.last_sync_;
    sync_count_ = other.sync_count_;
    record_count_ = other.record_count_;
    bytes_ = other.bytes_;
  }
  return *this;
}

EditJournal::~EditJournal() { close(); }

void EditJournal::close() {
  if (fd_ < 0) return;
  if (unsynced_) ::fsync(fd_);
  ::close(fd_);
  fd_ = -1;
}

Result<EditJournal> EditJournal::create(const std::string& path, const JournalHeader& header,
                                        const JournalOptions& options) {
  if (header.scan_path.size() >= kMaxPathBytes) return badInput(path + ": scan path too long");
  const std::string bytes = encodeHeader(header);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return journalError(path, "cannot create");
  if (!writeAllToDescriptor(fd, bytes.data(), bytes.size()) || ::fsync(fd) != 0) {
    const Error e = journalError(path, "cannot write the header");
    ::close(fd);
    ::unlink(path.c_str());
    return e;
  }
  syncFolder(fs::path(path).parent_path().string());  // the new entry must survive power loss
  EditJournal journal(path, fd, bytes.size(), options);
  journal.sync_count_ = 1;
  return journal;
}

Result<EditJournal> EditJournal::replace(const std::string& path, const JournalHeader& header,
                                         const std::vector<JournalRecord>& records,
                                         const JournalOptions& options) {
  if (header.scan_path.size() >= kMaxPathBytes) return badInput(path + ": scan path too long");
  std::string bytes = encodeHeader(header);
  for (const auto& r : records) {
    bytes += encodeRecord(r.kind, r.merge_with_previous, r.name, r.diff);
  }
  // Temporary file and rename: a crash now leaves the old journal or the new one, whole.
  if (auto s = writeFileAtomically(path, bytes.data(), bytes.size()); !s) return s.error();
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) return journalError(path, "cannot open for appending");
  EditJournal journal(path, fd, bytes.size(), options);
  journal.record_count_ = records.size();
  journal.sync_count_ = 1;
  return journal;
}

Result<EditJournal> EditJournal::resume(const std::string& path, uint64_t valid_bytes,
                                        const JournalOptions& options) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) return journalError(path, "cannot open for appending");
  if (::ftruncate(fd, static_cast<off_t>(valid_bytes)) != 0 || ::fsync(fd) != 0) {
    const Error e = journalError(path, "cannot cut off the damaged tail");
    ::close(fd);
    return e;
  }
  return EditJournal(path, fd, valid_bytes, options);
}

Result<JournalContents> EditJournal::read(const std::string& path) {
  auto bytes = readWholeFile(path);
  if (!bytes) return bytes.error();
  return parse(*bytes, path);
}

Result<JournalContents> EditJournal::parse(const std::string& data, const std::string& path) {
  ByteReader r(data.data(), data.size());
  JournalContents out;
  std::string magic;
  uint32_t version = 0, path_bytes = 0, header_crc = 0;
  if (!r.getBytes(sizeof(kMagic), magic) || magic != std::string(kMagic, sizeof(kMagic))) {
    return badInput(path + ": not an LPS Studio autosave journal (bad magic)");
  }
  if (!r.get(version) || version != kVersion) {
    return badInput(path + ": journal version " + std::to_string(version) + ", expected " +
                    std::to_string(kVersion));
  }
  if (!r.get(out.header.point_count) || !r.get(out.header.base_checksum) || !r.get(path_bytes) ||
      path_bytes >= kMaxPathBytes || !r.getBytes(path_bytes, out.header.scan_path)) {
    return badInput(path + ": journal header is truncated");
  }
  const std::size_t header_end = r.position();
  if (!r.get(header_crc) || header_crc != crc32(data.data(), header_end)) {
    return badInput(path + ": journal header is damaged (checksum mismatch)");
  }
  out.header_bytes = r.position();
  out.valid_bytes = r.position();
  while (r.remaining() > 0) {
    const std::size_t offset = r.position();
    uint32_t body_bytes = 0, body_crc = 0;
    std::string body;
    if (!r.get(body_bytes) || !r.getBytes(body_bytes, body) || !r.get(body_crc)) {
      out.tail_problem =
          "record at byte " + std::to_string(offset) + " is torn (file ends inside it)";
      break;
    }
    if (body_crc != crc32(body.data(), body.size())) {
      out.tail_problem = "record at byte " + std::to_string(offset) + " fails its checksum";
      break;
    }
    JournalRecord record;
    const std::string problem = decodeRecordBody(body, out.header.point_count, record);
    if (!problem.empty()) {
      out.tail_problem = "record at byte " + std::to_string(offset) + ": " + problem;
      break;
    }
    out.records.push_back(std::move(record));
    out.valid_bytes = r.position();
    out.record_ends.push_back(out.valid_bytes);
  }
  out.damaged_tail = !out.tail_problem.empty();
  return out;
}

Status EditJournal::append(const JournalRecord& record) {
  return append(record.kind, record.merge_with_previous, record.name, record.diff);
}

Status EditJournal::append(JournalRecordKind kind, bool merge_with_previous,
                           const std::string& name, const LabelDiff& diff) {
  if (fd_ < 0) return badInput("autosave journal " + path_ + " is closed");
  const std::string record = encodeRecord(kind, merge_with_previous, name, diff);
  // One write per record: a crash leaves a whole record or a torn one the reader drops.
  if (!writeAllToDescriptor(fd_, record.data(), record.size())) {
    const Error e = journalError(path_, "cannot append a record (disk full?)");
    // Later records must not land behind a half-written one, where replay would never reach.
    if (::ftruncate(fd_, static_cast<off_t>(bytes_)) != 0) close();
    return e;
  }
  bytes_ += record.size();
  ++record_count_;
  unsynced_ = true;
  return syncIfDue();
}

Status EditJournal::syncIfDue() {
  const auto now = options_.clock();
  if (!unsynced_ ||
      std::chrono::duration<double>(now - last_sync_).count() < options_.sync_interval_seconds) {
    return Status::ok();
  }
  return sync();
}

Status EditJournal::sync() {
  if (fd_ < 0) return badInput("autosave journal " + path_ + " is closed");
  if (!unsynced_) return Status::ok();
  if (::fsync(fd_) != 0) return journalError(path_, "fsync failed");
  unsynced_ = false;
  last_sync_ = options_.clock();
  ++sync_count_;
  return Status::ok();
}

Status EditJournal::remove() {
  ::close(fd_);
  fd_ = -1;
  unsynced_ = false;
  if (::unlink(path_.c_str()) != 0 && errno != ENOENT) {
    return journalError(path_, "cannot delete");
  }
  return Status::ok();
}

}  // namespace lps
