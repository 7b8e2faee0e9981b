#include "model/annotation/ScanExport.h"

#include <filesystem>
#include <set>

#include "model/io/AtomicFile.h"
#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"

namespace lps {

namespace fs = std::filesystem;

namespace {

Status copyFileAtomically(const std::string& from, const std::string& to) {
  Result<std::string> bytes = readWholeFile(from);
  if (!bytes) return bytes.error();
  return writeFileAtomically(to, bytes->data(), bytes->size());
}

Status makeFolder(const fs::path& folder) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return badInput(folder.string() + ": cannot create the folder: " + ec.message());
  return Status::ok();
}

}  // namespace

Status exportScans(const std::vector<ExportItem>& items, const std::string& out_root,
                   const ExportProgress& progress) {
  std::set<std::string> sequences_done;
  for (std::size_t k = 0; k < items.size(); ++k) {
    const ExportItem& item = items[k];
    Result<Scan> scan = readPointCloud(item.scan_path);
    if (!scan) return scan.error();
    Result<PanopticLabels> labels = readLabelFile(item.label_path, scan->size());
    if (!labels) return labels.error();
    const fs::path sequence = fs::path(out_root) / "sequences" / item.sequence;
    for (const char* sub : {"velodyne", "labels"}) {
      if (Status s = makeFolder(sequence / sub); !s) return s;
    }
    if (sequences_done.insert(item.sequence).second) {
      // poses.txt and calib.txt sit beside velodyne/ in the source sequence.
      const fs::path source = fs::path(item.scan_path).parent_path().parent_path();
      for (const char* name : {"poses.txt", "calib.txt"}) {
        std::error_code ec;
        if (!fs::exists(source / name, ec)) continue;
        if (Status s = copyFileAtomically((source / name).string(), (sequence / name).string());
            !s) {
          return s;
        }
      }
    }
    if (Status s = copyFileAtomically(item.scan_path,
                                      (sequence / "velodyne" / (item.frame + ".bin")).string());
        !s) {
      return s;
    }
    if (Status s = writeLabelFile((sequence / "labels" / (item.frame + ".label")).string(),
                                  labels.value());
        !s) {
      return s;
    }
    if (progress && !progress(k + 1, items.size())) return Status::ok();
  }
  return Status::ok();
}

}  // namespace lps
