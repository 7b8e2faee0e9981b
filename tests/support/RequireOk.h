#pragma once
// Set-up steps of tests and benchmarks that must not fail (writing a fixture file, say): a
// failed Status throws with its message, so the test fails there instead of running on files
// that were never written. GoogleTest reports the exception as a failure of the test.

#include <stdexcept>
#include <string>

#include "model/core/Result.h"

namespace lps::test {

inline void requireOk(const Status& status, const std::string& step = "set-up") {
  if (!status) throw std::runtime_error(step + " failed: " + status.message());
}

}  // namespace lps::test
