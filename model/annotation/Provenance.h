#pragma once
// Where a point's current label came from, so annotators can tell their own work from a
// network's guess and curation can weigh labels by trust.

#include <cstdint>

namespace lps {

// kGroundTruth (4) came last, so sidecars and journals written before it (values 0-3) still read.
enum class Provenance : uint8_t {
  kUnlabelled = 0,
  kPredicted = 1,
  kPseudo = 2,
  kManual = 3,
  kGroundTruth = 4,  // read from a label file without a sidecar: the dataset's own labels
};
constexpr int kProvenanceCount = 5;

inline const char* provenanceName(Provenance p) {
  switch (p) {
    case Provenance::kUnlabelled:
      return "unlabelled";
    case Provenance::kPredicted:
      return "predicted";
    case Provenance::kPseudo:
      return "pseudo";
    case Provenance::kManual:
      return "manual";
    case Provenance::kGroundTruth:
      return "ground truth";
  }
  return "unknown";
}

inline bool isValidProvenance(uint8_t value) { return value < kProvenanceCount; }

}  // namespace lps
