#include "inference/training/LaserMix.h"

#include <torch/torch.h>

#include <stdexcept>

namespace lps::inference {

std::vector<int> rowBands(int64_t height, int bands) {
  std::vector<int> band(static_cast<std::size_t>(height), 0);
  for (int k = 0; k < bands; ++k) {
    const int64_t begin = k * height / bands, end = (k + 1) * height / bands;
    for (int64_t r = begin; r < end; ++r) band[static_cast<std::size_t>(r)] = k;
  }
  return band;
}

TrainingSample laserMix(const TrainingSample& base, const TrainingSample& partner, int bands,
                        int partner_parity) {
  const int64_t h = base.semantic.size(0);
  if (!partner.semantic.sizes().equals(base.semantic.sizes()) ||
      !partner.input.sizes().equals(base.input.sizes())) {
    throw std::invalid_argument("laserMix: the two samples differ in size");
  }
  if (bands < 1 || bands > h) throw std::invalid_argument("laserMix: bands must be in [1, rows]");
  std::vector<uint8_t> from_partner;
  for (int band : rowBands(h, bands)) from_partner.push_back(band % 2 == partner_parity);
  const auto rows = torch::tensor(from_partner, torch::kBool).view({h, 1});  // broadcasts over W
  const auto partner_instance = torch::where(
      partner.instance > 0, partner.instance + kPartnerInstanceOffset, partner.instance);
  TrainingSample mixed;
  mixed.input = torch::where(rows, partner.input, base.input);
  mixed.range = torch::where(rows, partner.range, base.range);
  mixed.occupied = torch::where(rows, partner.occupied, base.occupied);
  mixed.semantic = torch::where(rows, partner.semantic, base.semantic);
  mixed.instance = torch::where(rows, partner_instance, base.instance);
  return mixed;
}

}  // namespace lps::inference
