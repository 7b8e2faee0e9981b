#include "model/annotation/ProvenanceFile.h"

#include <cstdint>
#include <filesystem>

#include "model/annotation/JournalChecksum.h"
#include "model/io/AtomicFile.h"
#include "model/io/ByteStreams.h"

namespace lps {

namespace {
namespace fs = std::filesystem;

constexpr char kMagic[8] = {'L', 'P', 'S', 'P', 'R', 'O', 'V', '1'};

}  // namespace

std::string provenancePathFor(const std::string& label_path) {
  const fs::path p(label_path);
  return (p.parent_path() / ("." + p.filename().string() + ".provenance")).string();
}

Status writeProvenanceFile(const std::string& label_path, const PanopticLabels& labels,
                           const std::vector<Provenance>& provenance) {
  if (provenance.size() != labels.size()) {
    return badInput(provenancePathFor(label_path) + ": " + std::to_string(provenance.size()) +
                    " provenance entries for " + std::to_string(labels.size()) + " labels");
  }
  ByteWriter w;
  w.putBytes(std::string(kMagic, sizeof(kMagic)));
  w.put(static_cast<uint64_t>(labels.size()));
  w.put(labelsChecksum(labels));
  for (Provenance p : provenance) w.put(static_cast<uint8_t>(p));
  return writeFileAtomically(provenancePathFor(label_path), w.bytes().data(), w.bytes().size());
}

Result<std::vector<Provenance>> readProvenanceFile(const std::string& label_path,
                                                   const PanopticLabels& labels) {
  const std::string path = provenancePathFor(label_path);
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::vector<Provenance>{};
  auto contents = readWholeFile(path);
  if (!contents) return contents.error();
  ByteReader r(contents->data(), contents->size());
  std::string magic;
  uint64_t count = 0, checksum = 0;
  if (!r.getBytes(sizeof(kMagic), magic) || magic != std::string(kMagic, sizeof(kMagic)) ||
      !r.get(count) || !r.get(checksum)) {
    return badInput(path + ": not a provenance file (bad header)");
  }
  if (count != labels.size() || r.remaining() != count) {
    return badInput(path + ": holds " + std::to_string(r.remaining()) + " of " +
                    std::to_string(count) + " entries for a label file of " +
                    std::to_string(labels.size()) + " points");
  }
  if (checksum != labelsChecksum(labels)) {
    return badInput(path + ": belongs to other labels (the label file was changed elsewhere)");
  }
  std::vector<Provenance> provenance(count);
  for (uint64_t i = 0; i < count; ++i) {
    uint8_t value = 0;
    r.get(value);
    if (!isValidProvenance(value)) {
      return badInput(path + ": unknown provenance " + std::to_string(value) + " at point " +
                      std::to_string(i));
    }
    provenance[i] = static_cast<Provenance>(value);
  }
  return provenance;
}

}  // namespace lps
