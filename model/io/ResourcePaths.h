#pragma once
// Where the shipped resources (schemas, default model) are found at run time.

#include <string>

namespace lps {

// $LPS_RESOURCES if set, else the installed share folder, else the source tree's resources/.
std::string resourceDir();
std::string defaultSchemaPath();  // resources/schemas/semantic-kitti.yaml
std::string resourcePath(const std::string& relative);

}  // namespace lps
