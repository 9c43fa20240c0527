// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/fap/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace toon::fap {

Status writeFileAtomic(const std::string& path, std::string_view bytes) {
  auto fail = [&](const std::string& what) {
    return Error{path, 0, 0, what + ": " + std::strerror(errno)};
  };
  std::string tmp = path + ".tmp-XXXXXX";
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) return fail("cannot create a temporary file beside it");
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      Status err = fail("cannot write");
      ::close(fd);
      ::unlink(tmp.c_str());
      return err;
    }
    done += static_cast<size_t>(n);
  }
  // mkstemp makes the file 0600; a saved document gets the modes any new file would get.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    Status err = fail("cannot flush");
    ::unlink(tmp.c_str());
    return err;
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    Status err = fail("cannot replace");
    ::unlink(tmp.c_str());
    return err;
  }
  return Ok{};
}

}  // namespace toon::fap
