#pragma once
// What a label file on disk looked like when a document read it or last wrote it: whether it
// existed, its size, modification time and an FNV-1a 64 checksum of its bytes. Before a save
// replaces the file, the document compares the file with its stamp, so that labels another
// window or program wrote meanwhile are never overwritten without asking.

#include <cstdint>
#include <string>

#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"

namespace lps {

struct LabelFileStamp {
  bool exists = false;
  uint64_t size = 0;
  int64_t mtime_ns = 0;  // 0: not known (a stamp made from labels in memory)
  uint64_t checksum = 0;
};

// Stamps the file at `path` (exists = false when there is none); fails only when the file exists
// but cannot be read.
Result<LabelFileStamp> stampLabelFile(const std::string& path);
// The stamp a label file holding exactly `labels` has, modification time unknown.
LabelFileStamp stampOfLabels(const PanopticLabels& labels);

// Whether the file at `path` differs from `stamp`: it appeared or went away, its size changed,
// or its checksum did (a file of the same size is read). A file rewritten with the same bytes
// does not count as changed. The modification time is recorded but not trusted: file times tick
// too coarsely to tell two quick writes apart.
Result<bool> labelFileChangedSince(const std::string& path, const LabelFileStamp& stamp);

// Where edits go when their label file changed on disk and the user keeps both:
// NNNNNN.label -> NNNNNN.mine.label beside it.
std::string mineCopyPath(const std::string& label_path);

}  // namespace lps
