#pragma once
// Who is working: the user name (LPS_USER, else the login name), the host and the process, as
// recorded in events and scan locks.

#include <cstdint>
#include <string>

namespace lps {

struct UserIdentity {
  std::string user;
  std::string host;
  int64_t pid = 0;
};

// LPS_USER when set, else USER / the password database entry, else "unknown".
std::string systemUserName();
// This process: systemUserName(), gethostname(), getpid(). `user` overrides the name when given.
UserIdentity currentIdentity(const std::string& user = "");
// Whether a process `pid` of this host exists (another user's counts too); an
// unknown pid (<= 0) counts as running.
bool processIsRunning(int64_t pid);

}  // namespace lps
