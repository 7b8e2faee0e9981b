#pragma once
// The SemanticKITTI schema the project ships, loaded once per test binary.

#include <gtest/gtest.h>

#include "model/io/ResourcePaths.h"
#include "model/schema/LabelSchema.h"

namespace lps::test {

inline const LabelSchema& kittiSchema() {
  static const LabelSchema schema = [] {
    auto s = LabelSchema::load(defaultSchemaPath());
    if (!s) ADD_FAILURE() << s.message();
    return s ? *s : LabelSchema{};
  }();
  return schema;
}

}  // namespace lps::test
