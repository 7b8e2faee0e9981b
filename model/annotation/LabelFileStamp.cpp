#include "model/annotation/LabelFileStamp.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "model/annotation/JournalChecksum.h"
#include "model/io/AtomicFile.h"

namespace lps {
namespace {

struct FileInfo {
  bool exists = false;
  uint64_t size = 0;
  int64_t mtime_ns = 0;
};

Result<FileInfo> fileInfo(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) return FileInfo{};
    return badInput(path + ": cannot check the label file: " + std::strerror(errno));
  }
  return FileInfo{true, static_cast<uint64_t>(st.st_size),
                  static_cast<int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec};
}

}  // namespace

Result<LabelFileStamp> stampLabelFile(const std::string& path) {
  Result<FileInfo> info = fileInfo(path);
  if (!info) return info.error();
  LabelFileStamp stamp;
  if (!info->exists) return stamp;
  Result<std::string> bytes = readWholeFile(path);
  if (!bytes) return bytes.error();
  stamp.exists = true;
  stamp.size = bytes->size();
  stamp.mtime_ns = info->mtime_ns;
  stamp.checksum = fnv1a64(bytes->data(), bytes->size());
  return stamp;
}

LabelFileStamp stampOfLabels(const PanopticLabels& labels) {
  LabelFileStamp stamp;
  stamp.exists = true;
  stamp.size = labels.size() * sizeof(uint32_t);
  stamp.checksum = labelsChecksum(labels);
  return stamp;
}

Result<bool> labelFileChangedSince(const std::string& path, const LabelFileStamp& stamp) {
  Result<FileInfo> info = fileInfo(path);
  if (!info) return info.error();
  if (info->exists != stamp.exists) return true;
  if (!info->exists) return false;
  if (info->size != stamp.size) return true;
  // An equal modification time proves nothing: file times tick with the kernel's coarse clock
  // (milliseconds), so two writes in a row can share one. The checksum decides.
  Result<LabelFileStamp> now = stampLabelFile(path);
  if (!now) return now.error();
  return now->checksum != stamp.checksum;
}

std::string mineCopyPath(const std::string& label_path) {
  const std::string suffix = ".label";
  const bool labelled =
      label_path.size() >= suffix.size() &&
      label_path.compare(label_path.size() - suffix.size(), suffix.size(), suffix) == 0;
  return labelled ? label_path.substr(0, label_path.size() - suffix.size()) + ".mine.label"
                  : label_path + ".mine.label";
}

}  // namespace lps
