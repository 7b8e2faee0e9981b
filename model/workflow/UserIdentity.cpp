#include "model/workflow/UserIdentity.h"

#include <pwd.h>
#include <unistd.h>

#include <cstdlib>

namespace lps {

std::string systemUserName() {
  for (const char* variable : {"LPS_USER", "USER", "LOGNAME"}) {
    const char* value = std::getenv(variable);
    if (value && *value) return value;
  }
  if (const passwd* entry = getpwuid(getuid()); entry && entry->pw_name) return entry->pw_name;
  return "unknown";
}

UserIdentity currentIdentity(const std::string& user) {
  UserIdentity id;
  id.user = user.empty() ? systemUserName() : user;
  char host[256] = {};
  id.host = gethostname(host, sizeof(host) - 1) == 0 ? host : "unknown";
  id.pid = static_cast<int64_t>(getpid());
  return id;
}

}  // namespace lps
