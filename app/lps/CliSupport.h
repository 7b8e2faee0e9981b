#pragma once
// What every `lps` subcommand shares: exit codes, error reporting, schema loading.

#include <iostream>
#include <string>

#include "model/core/Result.h"
#include "model/core/Scan.h"
#include "model/schema/LabelSchema.h"

namespace lps::cli {

// 0 success, 2 bad input (the message names the file and the problem), 1 internal error.
enum ExitCode : int { kSuccess = 0, kInternalError = 1, kBadInput = 2 };

inline int exitCode(const Error& error) {
  return error.kind == ErrorKind::kBadInput ? kBadInput : kInternalError;
}

inline int fail(const Error& error) {
  std::cerr << "lps: error: " << error.message << "\n";
  return exitCode(error);
}

inline void warn(const std::string& message) { std::cerr << "lps: warning: " << message << "\n"; }

// The given schema file, or the shipped SemanticKITTI schema when `path` is empty.
Result<LabelSchema> loadSchema(const std::string& path);
// The same, but a nuScenes scan defaults to the shipped nuScenes schema.
Result<LabelSchema> loadSchemaFor(const std::string& path, const Scan& scan);

}  // namespace lps::cli
