#include "inference/training/HeldOutScans.h"

#include <map>

#include "inference/pseudo/Sha256.h"

namespace lps::inference {

Result<std::string> scanFingerprint(const ScanEntry& entry) {
  auto scan = SemanticKittiDataset::loadScan(entry);
  if (!scan) return scan.error();
  Sha256 hash;
  for (const LidarPoint& p : scan->points) {
    const float xyz[3] = {p.x, p.y, p.z};
    hash.update(xyz, sizeof(xyz));
  }
  return hash.hexDigest();
}

Result<std::vector<HeldOutMatch>> findHeldOutScans(const std::vector<ScanEntry>& candidates,
                                                   const std::vector<ScanEntry>& held_out) {
  std::map<std::string, std::string> validation;  // fingerprint -> path
  for (const ScanEntry& s : held_out) {
    auto f = scanFingerprint(s);
    if (!f) return f.error();
    validation.emplace(*f, s.scan_path);
  }
  std::vector<HeldOutMatch> matches;
  for (const ScanEntry& s : candidates) {
    auto f = scanFingerprint(s);
    if (!f) return f.error();
    if (auto it = validation.find(*f); it != validation.end()) {
      matches.push_back({s.scan_path, it->second});
    }
  }
  return matches;
}

Result<std::vector<ScanEntry>> allScansOf(const std::string& root) {
  auto ds = SemanticKittiDataset::open(root, {});
  if (!ds) return ds.error();
  return ds->allScans();
}

Status refuseHeldOutScans(const std::vector<ScanEntry>& candidates,
                          const std::string& held_out_root, const std::string& what) {
  auto held_out = allScansOf(held_out_root);
  if (!held_out) return held_out.error();
  auto matches = findHeldOutScans(candidates, *held_out);
  if (!matches) return matches.error();
  if (matches->empty()) return Status::ok();
  const HeldOutMatch& m = matches->front();
  return badInput(what + ": " + m.scan_path + " is the held-out validation scan " +
                  m.held_out_path + " (" + std::to_string(matches->size()) +
                  " such scans): refusing to train on it");
}

}  // namespace lps::inference
