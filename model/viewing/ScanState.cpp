#include "model/viewing/ScanState.h"

namespace lps {

std::string scanStateWords(const ScanState& state) {
  std::string words = state.labelled ? "labelled" : "unlabelled";
  if (state.predicted) words += ", predicted";
  if (state.edited) words += ", edited (unsaved)";
  if (state.saved) words += ", saved";
  return words;
}

}  // namespace lps
