#pragma once
// Which scans make up each training batch when simulated (labelled) scans are trained together
// with real pseudo-labelled ones: every slot's domain and scan, whether it is mixed with a scan
// of the other domain (LaserMix, or simulated things pasted into a real scan) and whether its
// remission is dropped. Everything derives from
// (seed, step, slot), so a resumed run sees the batches an uninterrupted one would, and with no
// pseudo set, mixing or dropout the batches are those of plain training.

#include <cstddef>
#include <cstdint>

namespace lps::inference {

enum class SampleDomain { kLabelled, kPseudo };

enum class MixMode {
  kNone,
  kLaserMix,  // either domain's slots take every other inclination band from the other's scan
  kThings,    // pseudo-labelled slots receive the simulated things of a labelled scan
};

struct MixingOptions {
  MixMode mode = MixMode::kNone;
  int bands = 4;             // LaserMix's inclination bands (LaserMix itself draws 2-6)
  double probability = 0.5;  // share of the slots that mode mixes that are mixed
};

struct BatchCompositionOptions {
  uint64_t seed = 1;
  int batch_size = 2;
  std::size_t labelled_scans = 0;
  std::size_t pseudo_scans = 0;
  int64_t pseudo_only_steps = 0;  // the paper's schedule: these first steps on pseudo labels only
  double pseudo_ratio = 0.0;      // then this share of the slots from the pseudo set
  MixingOptions mixing;
  double remission_dropout = 0.0;  // probability that a slot's scan loses its remission
};

struct SlotPlan {
  SampleDomain domain = SampleDomain::kLabelled;
  std::size_t scan = 0;
  uint64_t augmentation_seed = 0;
  bool drop_remission = false;
  bool mixed = false;
  std::size_t partner = 0;  // a scan of the other domain
  uint64_t partner_augmentation_seed = 0;
  int partner_parity = 0;  // bands k with k % 2 == parity come from the partner
};

// The pseudo share at `step`: 1 during the pseudo-only steps, `pseudo_ratio` after.
double pseudoShareAt(const BatchCompositionOptions& options, int64_t step);

// Slot k = step * batch + slot is pseudo when floor((k + 1) r) > floor(k r): exactly r of any
// run of slots (up to one), spread evenly, with no random draw.
bool slotIsPseudo(int64_t global_slot, double share);

SlotPlan planSlot(const BatchCompositionOptions& options, int64_t step, int slot);

// A uniform draw in [0, 1) from (seed, step, slot, purpose): independent streams per purpose.
double slotDraw(uint64_t seed, int64_t step, int slot, uint64_t purpose);

}  // namespace lps::inference
