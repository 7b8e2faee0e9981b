#include "app/lps/CliSupport.h"

#include "model/io/ResourcePaths.h"

namespace lps::cli {

Result<LabelSchema> loadSchema(const std::string& path) {
  return LabelSchema::load(path.empty() ? defaultSchemaPath() : path);
}

}  // namespace lps::cli
