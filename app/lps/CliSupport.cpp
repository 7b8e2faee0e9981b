#include "app/lps/CliSupport.h"

#include "model/io/ResourcePaths.h"
#include "model/nuscenes/NuScenesSchema.h"

namespace lps::cli {

Result<LabelSchema> loadSchema(const std::string& path) {
  return LabelSchema::load(path.empty() ? defaultSchemaPath() : path);
}

Result<LabelSchema> loadSchemaFor(const std::string& path, const Scan& scan) {
  if (path.empty() && scan.sensor == SensorHint::kNuScenes32) {
    return LabelSchema::load(nuScenesSchemaPath());
  }
  return loadSchema(path);
}

}  // namespace lps::cli
