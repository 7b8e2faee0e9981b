#include "model/io/ResourcePaths.h"

#include <cstdlib>
#include <filesystem>

#ifndef LPS_SOURCE_RESOURCE_DIR
#define LPS_SOURCE_RESOURCE_DIR ""
#endif
#ifndef LPS_INSTALL_RESOURCE_DIR
#define LPS_INSTALL_RESOURCE_DIR ""
#endif

namespace lps {

std::string resourceDir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("LPS_RESOURCES"); env && *env) return env;
  if (fs::is_directory(LPS_INSTALL_RESOURCE_DIR "/schemas")) return LPS_INSTALL_RESOURCE_DIR;
  return LPS_SOURCE_RESOURCE_DIR;
}

std::string resourcePath(const std::string& relative) { return resourceDir() + "/" + relative; }

std::string defaultSchemaPath() { return resourcePath("schemas/semantic-kitti.yaml"); }

}  // namespace lps
