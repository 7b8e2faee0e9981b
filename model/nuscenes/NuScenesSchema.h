#pragma once
// Where the shipped nuScenes label schema (32 general classes, 16 challenge classes) lives.

#include <string>

#include "model/io/ResourcePaths.h"

namespace lps {

inline std::string nuScenesSchemaPath() { return resourcePath("schemas/nuscenes.yaml"); }

}  // namespace lps
