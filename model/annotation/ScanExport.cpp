#include "model/annotation/ScanExport.h"

#include <cstring>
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

// The scan as a KITTI .bin: LidarPoint has the record's layout (static_assert in Scan.h).
Status writeScanAsKittiBin(const Scan& scan, const std::string& path) {
  return writeFileAtomically(path, scan.points.data(), scan.points.size() * sizeof(LidarPoint));
}

// Reads the written pair back: same point records bit for bit, same labels.
Status verifyWritten(const Scan& scan, const PanopticLabels& labels, const std::string& bin_path,
                     const std::string& label_path) {
  Result<Scan> bin = readKittiBin(bin_path);
  if (!bin) return badInput("export check: " + bin.message());
  if (bin->size() != scan.size() ||
      std::memcmp(bin->points.data(), scan.points.data(), scan.size() * sizeof(LidarPoint)) != 0) {
    return badInput(bin_path + ": export check failed: the file read back holds " +
                    std::to_string(bin->size()) + " points that differ from the " +
                    std::to_string(scan.size()) + " points written");
  }
  Result<PanopticLabels> back = readLabelFile(label_path, scan.size());
  if (!back) return badInput("export check: " + back.message());
  if (back->values() != labels.values()) {
    return badInput(label_path + ": export check failed: the labels read back differ");
  }
  return Status::ok();
}

Status makeFolder(const fs::path& folder) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return badInput(folder.string() + ": cannot create the folder: " + ec.message());
  return Status::ok();
}

}  // namespace

Result<std::size_t> exportScans(const std::vector<ExportItem>& items, const std::string& out_root,
                                const ExportProgress& progress) {
  std::set<std::string> sequences_done;
  std::size_t written = 0;
  for (std::size_t k = 0; k < items.size(); ++k) {
    const ExportItem& item = items[k];
    Result<Scan> scan = readPointCloud(item.scan_path);
    if (!scan) return scan.error();
    Result<PanopticLabels> labels = readLabelFile(item.label_path, scan->size());
    if (!labels) return labels.error();
    const fs::path sequence = fs::path(out_root) / "sequences" / item.sequence;
    for (const char* sub : {"velodyne", "labels"}) {
      if (Status s = makeFolder(sequence / sub); !s) return s.error();
    }
    if (sequences_done.insert(item.sequence).second) {
      // poses.txt and calib.txt sit beside velodyne/ in the source sequence.
      const fs::path source = fs::path(item.scan_path).parent_path().parent_path();
      for (const char* name : {"poses.txt", "calib.txt"}) {
        std::error_code ec;
        if (!fs::exists(source / name, ec)) continue;
        if (Status s = copyFileAtomically((source / name).string(), (sequence / name).string());
            !s) {
          return s.error();
        }
      }
    }
    const std::string bin_path = (sequence / "velodyne" / (item.frame + ".bin")).string();
    const std::string label_path = (sequence / "labels" / (item.frame + ".label")).string();
    if (Status s = writeScanAsKittiBin(*scan, bin_path); !s) return s.error();
    if (Status s = writeLabelFile(label_path, labels.value()); !s) return s.error();
    if (Status s = verifyWritten(*scan, *labels, bin_path, label_path); !s) return s.error();
    ++written;
    if (progress && !progress(k + 1, items.size())) break;
  }
  return written;
}

}  // namespace lps
