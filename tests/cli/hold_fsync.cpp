// A test stand-in for a long save: preloaded (LD_PRELOAD), fsync on a file whose path holds
// TOON_HOLD_MATCH (".tmp-" where unset) waits up to 60 s before it flushes, so that a test sees
// the temporary beside its target and signals the saver while it is there. Test-only; the
// product never loads it.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <dlfcn.h>
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

extern "C" int fsync(int fd) {
  using Fsync = int (*)(int);
  static Fsync real = reinterpret_cast<Fsync>(::dlsym(RTLD_NEXT, "fsync"));
  char link[64];
  char path[4096];
  std::snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = ::readlink(link, path, sizeof path - 1);
  const char* match = std::getenv("TOON_HOLD_MATCH");
  if (n > 0) {
    path[n] = 0;
    if (std::strstr(path, match != nullptr && *match != 0 ? match : ".tmp-") != nullptr) {
      for (int i = 0; i < 6000; ++i) {  // 60 s in steps of 10 ms; a signal ends it sooner
        const timespec step{0, 10 * 1000 * 1000};
        ::nanosleep(&step, nullptr);
      }
    }
  }
  return real(fd);
}
