#pragma once
// Every lock of a project database, for `lps status`: who edits which scan and since when.

#include <vector>

#include "model/core/Result.h"
#include "model/workflow/ProjectDatabase.h"
#include "model/workflow/ScanLocks.h"

namespace lps {

// Ordered by scan name.
Result<std::vector<ScanLock>> allScanLocks(const ProjectDatabase& db);

}  // namespace lps
