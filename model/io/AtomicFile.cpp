#include "model/io/AtomicFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace lps {
namespace fs = std::filesystem;
namespace {

Error ioError(const std::string& path, const std::string& what) {
  return badInput("cannot write " + path + ": " + what + " (" + std::strerror(errno) + ")");
}

}  // namespace

bool writeAllToDescriptor(int fd, const void* data, std::size_t bytes) {
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t n = ::write(fd, p, bytes);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    bytes -= static_cast<std::size_t>(n);
  }
  return true;
}

void syncFolder(const std::string& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

Status writeFileAtomically(const std::string& path, const void* data, std::size_t bytes,
                           const AtomicWriteOptions& options) {
  const fs::path target(path);
  const fs::path folder = target.parent_path();
  std::string tmpl = (folder / ("." + target.filename().string() + ".tmp.XXXXXX")).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) return ioError(path, "cannot create a temporary file in its folder");
  // The first failing step names the problem; its errno goes into the message.
  const char* failure = nullptr;
  int failure_errno = 0;
  if (!writeAllToDescriptor(fd, data, bytes)) {
    failure = "write failed (disk full?)";
  } else if (::fsync(fd) != 0) {
    failure = "flush failed";
  }
  if (failure) failure_errno = errno;
  ::fchmod(fd, 0644);
  if (::close(fd) != 0 && !failure) {
    failure = "flush failed";
    failure_errno = errno;
  }
  if (failure) {
    ::unlink(tmpl.c_str());
    errno = failure_errno;
    return ioError(path, failure);
  }
  if (options.keep_backup && fs::exists(target)) {
    const std::string backup = path + ".bak";
    ::unlink(backup.c_str());
    if (::link(path.c_str(), backup.c_str()) != 0) {
      std::error_code ec;
      fs::copy_file(target, backup, fs::copy_options::overwrite_existing, ec);
      if (ec) {
        ::unlink(tmpl.c_str());
        return ioError(path, "cannot keep a backup at " + backup);
      }
    }
  }
  if (::rename(tmpl.c_str(), path.c_str()) != 0) {
    ::unlink(tmpl.c_str());
    return ioError(path, "rename of the temporary file failed");
  }
  syncFolder(folder.string());
  return Status::ok();
}

Result<std::string> readWholeFile(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return badInput(path + ": no such file");
  if (fs::is_directory(path, ec)) return badInput(path + ": is a folder, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return badInput(path + ": cannot open for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) return badInput(path + ": read error");
  return buffer.str();
}

}  // namespace lps
