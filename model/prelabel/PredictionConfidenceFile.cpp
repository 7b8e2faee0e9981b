#include "model/prelabel/PredictionConfidenceFile.h"

#include "model/io/AtomicFile.h"

namespace lps {

Status writePredictionConfidenceFile(const std::string& path, const std::vector<float>& confidence,
                                     const std::vector<float>& vote_share) {
  const bool have_votes = vote_share.size() == confidence.size();
  std::vector<float> values;
  values.reserve(2 * confidence.size());
  for (std::size_t i = 0; i < confidence.size(); ++i) {
    values.push_back(confidence[i]);
    values.push_back(have_votes ? vote_share[i] : 1.f);
  }
  return writeFileAtomically(path, values.data(), values.size() * sizeof(float));
}

}  // namespace lps
