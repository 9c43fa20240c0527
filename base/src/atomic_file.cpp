// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/base/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>

#include "toon/base/temporary.h"

namespace toon::base {

Result<SaveTarget> saveTarget(const std::string& path, bool folder) {
  SaveTarget t;
  t.path = path;
  struct stat st;
  t.exists = ::lstat(path.c_str(), &st) == 0;
  // A link is written through: what it leads to is replaced, the link stays as it was.
  if (t.exists && S_ISLNK(st.st_mode)) {
    char real[PATH_MAX];
    if (::realpath(path.c_str(), real) == nullptr) {
      return Error{path, 0, 0,
                   std::string("is a symbolic link whose target cannot be reached, so it is not "
                               "replaced: ") +
                       std::strerror(errno)};
    }
    t.path = real;
    t.exists = ::stat(t.path.c_str(), &st) == 0;
  }
  if (t.exists && folder && !S_ISDIR(st.st_mode)) {
    return Error{path, 0, 0, "is not a folder (a file, a device or a FIFO); not replaced"};
  }
  if (t.exists && !folder && !S_ISREG(st.st_mode)) {
    return Error{path, 0, 0, "is not a regular file (a folder, a device or a FIFO); not replaced"};
  }
  if (t.exists) {
    t.mode = st.st_mode & 07777;
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    t.mode = (folder ? 0777 : 0666) & ~mask;
  }
  return t;
}

Status writeFileAtomic(const std::string& path, std::string_view bytes) {
  auto fail = [&](const std::string& what) {
    return Error{path, 0, 0, what + ": " + std::strerror(errno)};
  };
  auto target = saveTarget(path);
  if (!target) return target.error();
  const SaveTarget& t = target.value();
  int fd = -1;
  auto tmp = Temporary::createFile(t.path + ".tmp-", fd);
  if (!tmp)
    return Error{path, 0, 0, "cannot create a temporary file beside it: " + tmp.error().message};
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      Status err = fail("cannot write");
      ::close(fd);
      return err;  // the temporary goes with `tmp`
    }
    done += static_cast<size_t>(n);
  }
  // The temporary is made 0600. A replaced file keeps its own modes (a private 0600 file stays
  // private); a new one gets the modes any new file would get.
  ::fchmod(fd, t.mode);
  if (::fsync(fd) != 0) {
    Status err = fail("cannot flush");
    ::close(fd);
    return err;
  }
  if (::close(fd) != 0) return fail("cannot flush");
  if (::rename(tmp.value().path().c_str(), t.path.c_str()) != 0) return fail("cannot replace");
  tmp.value().release();
  return Ok{};
}

}  // namespace toon::base
