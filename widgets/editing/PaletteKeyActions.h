#pragma once
// The palette's class keys as action-table rows: one row per class of the schema that has a key
// (in benchmark mode the keys of the other classes do nothing: the palette ignores classes it
// does not list). Their key-map words name each bank of keys with its first and last class.

#include <cstdint>
#include <functional>

#include "model/schema/LabelSchema.h"
#include "widgets/actions/ActionSpec.h"

namespace lps {

ActionTableRows paletteKeyRows(const LabelSchema& schema,
                               const std::function<void(uint32_t raw)>& pick);

}  // namespace lps
