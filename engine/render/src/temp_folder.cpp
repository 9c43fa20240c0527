// SPDX-License-Identifier: GPL-3.0-or-later
#include "temp_folder.h"

#include <dirent.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>

namespace toon::render {
namespace {

constexpr int kSlots = 8;

// What the signal handler may touch: plain memory, written before `used` says it is there, so a
// signal at any moment sees whole paths only.
struct Slot {
  volatile sig_atomic_t used = 0;
  volatile pid_t child = 0;
  char folder[PATH_MAX];
};

Slot g_slots[kSlots];
std::mutex g_mutex;  // guards taking and freeing slots (never taken in the handler)
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
struct sigaction g_previous[3];
bool g_installed = false;

// Removes the files in a folder (not below: the folder holds none) and the folder, with system
// calls only, as a signal handler may.
void removeFolder(const char* folder) {
  const int fd = ::open(folder, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    alignas(8) char buf[8192];  // on the stack: a signal may interrupt a destructor here
    for (;;) {
      const ssize_t n = ::getdents64(fd, buf, sizeof buf);
      if (n <= 0) break;
      for (ssize_t at = 0; at < n;) {
        const auto* d = reinterpret_cast<const struct dirent64*>(buf + at);
        at += d->d_reclen;
        const char* name = d->d_name;
        if (name[0] == '.' && (name[1] == 0 || (name[1] == '.' && name[2] == 0))) continue;
        ::unlinkat(fd, name, 0);
      }
    }
    ::close(fd);
  }
  ::rmdir(folder);
}

// Async-signal-safe: kill, waitpid, system calls on files, sigaction and raise only.
extern "C" void removeOnSignal(int sig) {
  const int saved = errno;
  for (Slot& s : g_slots) {
    if (!s.used) continue;
    if (s.child > 0) {
      ::kill(s.child, SIGKILL);
      ::waitpid(s.child, nullptr, 0);
    }
    removeFolder(s.folder);
    s.used = 0;
  }
  for (int i = 0; i < 3; ++i) {
    if (kSignals[i] == sig) ::sigaction(sig, &g_previous[i], nullptr);
  }
  errno = saved;
  // Blocked while this handler runs; delivered, to the previous disposition, once it returns.
  ::raise(sig);
}

void installHandlers() {
  if (g_installed) return;
  g_installed = true;
  for (int i = 0; i < 3; ++i) {
    struct sigaction now {};
    ::sigaction(kSignals[i], nullptr, &g_previous[i]);
    if (g_previous[i].sa_handler == SIG_IGN) continue;  // e.g. a background job's SIGINT
    now.sa_handler = removeOnSignal;
    sigfillset(&now.sa_mask);
    now.sa_flags = SA_RESTART;
    ::sigaction(kSignals[i], &now, nullptr);
  }
}

}  // namespace

fap::Result<std::unique_ptr<TempFolder>> TempFolder::create(const std::string& target) {
  namespace fs = std::filesystem;
  const fs::path t(target);
  const fs::path dir = t.parent_path().empty() ? fs::path(".") : t.parent_path();
  std::string pattern = (dir / ("." + t.filename().string() + ".tmp-XXXXXX")).string();
  if (pattern.size() >= PATH_MAX - 64) return fap::Error{target, 0, 0, "the path is too long"};
  std::unique_ptr<TempFolder> f(new TempFolder());
  std::lock_guard<std::mutex> lock(g_mutex);
  for (int i = 0; i < kSlots && f->slot_ < 0; ++i) {
    if (!g_slots[i].used) f->slot_ = i;
  }
  if (f->slot_ < 0) return fap::Error{target, 0, 0, "too many renders at once"};
  if (::mkdtemp(pattern.data()) == nullptr) {
    const int e = errno;
    f->slot_ = -1;
    return fap::Error{target, 0, 0,
                      "cannot make a temporary folder beside it: " + std::string(strerror(e))};
  }
  f->path_ = pattern;
  Slot& s = g_slots[f->slot_];
  std::memcpy(s.folder, pattern.c_str(), pattern.size() + 1);
  s.child = 0;
  installHandlers();
  s.used = 1;
  return f;
}

TempFolder::~TempFolder() {
  if (slot_ < 0) return;
  std::lock_guard<std::mutex> lock(g_mutex);
  Slot& s = g_slots[slot_];
  if (!s.used) return;  // a handler that did not end the process removed it already
  removeFolder(s.folder);
  s.used = 0;
}

std::string TempFolder::file(const std::string& name) const {
  return path_ + "/" + name;
}

void TempFolder::setChild(pid_t pid) {
  g_slots[slot_].child = pid;
}

}  // namespace toon::render
