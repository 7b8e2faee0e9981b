#include "model/workflow/UserIdentity.h"

#include <pwd.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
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

bool processIsRunning(int64_t pid) {
  if (pid <= 0) return true;  // unknown: never taken for ended (and kill(0) means the group)
  // Signal 0 checks for the process without sending anything; EPERM: it runs as another user.
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace lps
