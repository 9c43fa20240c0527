// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/base/bounded_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>

namespace toon::base {
namespace {

std::string systemReason(const char* what) {
  return std::string(what) + ": " + std::strerror(errno);
}

// Why a file of this mode is not read, or empty for a regular file.
std::string notRegular(mode_t mode) {
  if (S_ISREG(mode)) return {};
  if (S_ISDIR(mode)) return "is a folder, not a file";
  if (S_ISFIFO(mode)) return "is a pipe (FIFO), not a regular file";
  if (S_ISSOCK(mode)) return "is a socket, not a regular file";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device, not a regular file";
  return "is not a regular file";
}

// Opens a regular file, checking its kind before opening (so a FIFO is never opened) and again on
// the descriptor (so a swap in between is caught). Returns the descriptor, or -1 with `why` set.
int openRegular(const std::string& path, struct stat& st, std::string& why) {
  if (::stat(path.c_str(), &st) != 0) {
    why = systemReason("cannot open");
    return -1;
  }
  if (why = notRegular(st.st_mode); !why.empty()) return -1;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) {
    why = systemReason("cannot open");
    return -1;
  }
  struct stat now;
  if (::fstat(fd, &now) != 0 || now.st_dev != st.st_dev || now.st_ino != st.st_ino ||
      !(why = notRegular(now.st_mode)).empty()) {
    if (why.empty()) why = "changed while it was opened";
    ::close(fd);
    return -1;
  }
  st = now;
  // Regular files ignore O_NONBLOCK; clear it anyway so stdio sees an ordinary descriptor.
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return fd;
}

}  // namespace

Result<std::string> readFileBounded(const std::string& path, size_t max_bytes) {
  struct stat st;
  std::string why;
  const int fd = openRegular(path, st, why);
  if (fd < 0) return Error{path, 0, 0, why};
  auto tooLarge = [&](const std::string& size) {
    return Error{path, 0, 0,
                 "is " + size + " bytes; at most " + std::to_string(max_bytes) + " are read"};
  };
  if (st.st_size < 0 || static_cast<unsigned long long>(st.st_size) > max_bytes) {
    ::close(fd);
    return tooLarge(std::to_string(st.st_size));
  }
  std::string out;
  out.resize(static_cast<size_t>(st.st_size));
  size_t done = 0;
  // The file may grow while it is read: read one byte past the cap at most.
  for (;;) {
    if (done == out.size()) {
      if (out.size() > max_bytes) break;
      out.resize(std::min(max_bytes + 1, std::max<size_t>(out.size() * 2, 4096)));
    }
    const ssize_t n = ::read(fd, out.data() + done, out.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      Error e{path, 0, 0, systemReason("cannot read")};
      ::close(fd);
      return e;
    }
    if (n == 0) break;
    done += static_cast<size_t>(n);
  }
  ::close(fd);
  if (done > max_bytes) return tooLarge("more than " + std::to_string(max_bytes));
  out.resize(done);
  return out;
}

Result<FilePtr> openRegularFile(const std::string& path) {
  struct stat st;
  std::string why;
  const int fd = openRegular(path, st, why);
  if (fd < 0) return Error{path, 0, 0, why};
  FilePtr f(::fdopen(fd, "rb"));
  if (!f) {
    Error e{path, 0, 0, systemReason("cannot open")};
    ::close(fd);
    return e;
  }
  return f;
}

Result<std::string> resolveInside(const std::string& folder, std::string_view relative) {
  const std::string name(relative);
  auto refuse = [&](const std::string& why) { return Error{name, 0, 0, why}; };
  if (relative.empty()) return refuse("an empty file name");
  if (relative.find('\0') != std::string_view::npos) return refuse("a file name with a NUL byte");
  if (relative.front() == '/') {
    return refuse(
        "is an absolute path; only files in the folder of the file that names them "
        "are read");
  }
  for (size_t at = 0; at <= relative.size();) {
    size_t end = relative.find('/', at);
    if (end == std::string_view::npos) end = relative.size();
    if (relative.substr(at, end - at) == "..") {
      return refuse("goes up ('..') out of the folder of the file that names it");
    }
    at = end + 1;
  }
  char buf[PATH_MAX];
  const std::string base = folder.empty() ? std::string(".") : folder;
  if (::realpath(base.c_str(), buf) == nullptr)
    return refuse(systemReason("cannot open its folder"));
  std::string root(buf);
  if (root.back() != '/') root += '/';
  const std::string joined = base + "/" + name;
  if (::realpath(joined.c_str(), buf) == nullptr) return refuse(systemReason("cannot open"));
  const std::string real(buf);
  if (real.compare(0, root.size(), root) != 0) {
    return refuse("is a link that leads out of the folder of the file that names it");
  }
  struct stat st;
  if (::stat(real.c_str(), &st) != 0) return refuse(systemReason("cannot open"));
  if (std::string why = notRegular(st.st_mode); !why.empty()) return refuse(why);
  return real;
}

std::string folderOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return {};
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

}  // namespace toon::base
