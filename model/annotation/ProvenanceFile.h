#pragma once
// Per-point provenance kept beside a label file, so that after a save and reopen annotators
// still tell their own work from accepted network labels (the .label format has no room for it).
// `labels/.NNNNNN.label.provenance`, hidden like the autosave journal:
//   "LPSPROV1", uint64 point count, uint64 labelsChecksum of the labels it describes,
//   one byte per point (Provenance), in the machine's byte order (model/io/ByteStreams.h).
// The checksum ties it to one exact label file: after any other tool rewrites the labels, the
// sidecar no longer applies and is ignored (with a note), never applied to the wrong labels.

#include <string>
#include <vector>

#include "model/annotation/Provenance.h"
#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"

namespace lps {

std::string provenancePathFor(const std::string& label_path);

// Written atomically; a failure leaves the previous sidecar intact.
Status writeProvenanceFile(const std::string& label_path, const PanopticLabels& labels,
                           const std::vector<Provenance>& provenance);

// The sidecar's provenance for exactly these labels. Empty when there is no sidecar; an error
// naming the reason when it is damaged or belongs to other labels.
Result<std::vector<Provenance>> readProvenanceFile(const std::string& label_path,
                                                   const PanopticLabels& labels);

}  // namespace lps
