#include "model/annotation/PendingJournals.h"

#include <filesystem>

#include "model/annotation/EditJournal.h"

namespace lps {

std::vector<std::size_t> scansWithJournals(const std::vector<ScanEntry>& entries) {
  std::vector<std::size_t> out;
  std::error_code ec;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    if (entries[k].label_path.empty()) continue;
    if (std::filesystem::exists(journalPathFor(entries[k].label_path), ec)) out.push_back(k);
  }
  return out;
}

}  // namespace lps
