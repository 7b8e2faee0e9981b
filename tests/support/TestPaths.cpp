// The only test object that holds the checkout's absolute paths (see tests/CMakeLists.txt).
#include "tests/support/TestData.h"

namespace lps::test {

std::string configuredSharedDataDir() { return LPS_SHARED_DATA_DIR; }
std::string sourceDir() { return LPS_SOURCE_DIR; }
std::string binaryDir() { return LPS_BINARY_DIR; }

}  // namespace lps::test
