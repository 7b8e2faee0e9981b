#include "inference/training/BatchComposition.h"

#include <cmath>

#include "inference/training/SampleLoader.h"

namespace lps::inference {
namespace {

enum Purpose : uint64_t { kMix = 1, kPartner = 2, kParity = 3, kRemission = 4 };

// SplitMix64's finaliser: consecutive inputs give unrelated outputs.
uint64_t mix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// The augmentation seed plain training has always used for a slot.
uint64_t augmentationSeed(uint64_t seed, int64_t step, int slot) {
  return seed ^ (static_cast<uint64_t>(step) * 7919ull + slot) * 0x9E3779B97F4A7C15ull;
}

}  // namespace

double slotDraw(uint64_t seed, int64_t step, int slot, uint64_t purpose) {
  const uint64_t h = mix64(mix64(mix64(seed) ^ static_cast<uint64_t>(step)) ^
                           (static_cast<uint64_t>(slot) << 8 | purpose));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

double pseudoShareAt(const BatchCompositionOptions& o, int64_t step) {
  return step < o.pseudo_only_steps ? 1.0 : o.pseudo_ratio;
}

bool slotIsPseudo(int64_t k, double share) {
  return std::floor((k + 1) * share) > std::floor(k * share);
}

SlotPlan planSlot(const BatchCompositionOptions& o, int64_t step, int slot) {
  SlotPlan p;
  const int64_t k = step * o.batch_size + slot;
  const bool pseudo = o.pseudo_scans > 0 && slotIsPseudo(k, pseudoShareAt(o, step));
  p.domain = pseudo ? SampleDomain::kPseudo : SampleDomain::kLabelled;
  p.scan =
      scanIndexFor(o.seed, step, o.batch_size, slot, pseudo ? o.pseudo_scans : o.labelled_scans);
  p.augmentation_seed = augmentationSeed(o.seed, step, slot);
  p.drop_remission = slotDraw(o.seed, step, slot, kRemission) < o.remission_dropout;
  const std::size_t others = pseudo ? o.labelled_scans : o.pseudo_scans;
  const bool mixable =
      o.mixing.mode == MixMode::kLaserMix || (o.mixing.mode == MixMode::kThings && pseudo);
  if (mixable && others > 0 && slotDraw(o.seed, step, slot, kMix) < o.mixing.probability) {
    p.mixed = true;
    p.partner = static_cast<std::size_t>(slotDraw(o.seed, step, slot, kPartner) * others);
    p.partner_augmentation_seed = mix64(p.augmentation_seed);
    p.partner_parity = slotDraw(o.seed, step, slot, kParity) < 0.5 ? 0 : 1;
  }
  return p;
}

}  // namespace lps::inference
