// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/base/temporary.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>

namespace toon::base {
namespace {

// A slot's states: free; claimed by a thread that is writing its path (the handler skips it);
// live (its path is whole, and may exist).
constexpr int kFree = 0, kClaimed = 1, kLive = 2;

static_assert(std::atomic<int>::is_always_lock_free && std::atomic<bool>::is_always_lock_free,
              "the signal handler reads the slots' atomics");

// What the signal handler may touch: lock-free atomics and plain memory, the path written before
// the state says live, so a signal at any moment sees whole paths only.
struct Slot {
  std::atomic<int> state{kFree};
  std::atomic<int> child{0};  // a pid_t
  std::atomic<bool> folder{false};
  char path[PATH_MAX];
};

Slot g_slots[kTemporarySlots];
// Set by the handler before it reads the slots: a thread that makes a slot live after that waits
// for the end instead of creating the temporary (seq_cst on both sides, so one of the two sees the
// other).
std::atomic<bool> g_dying{false};
std::atomic<bool> g_installed{false};
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

// Removes the files in a folder (not below: temporaries hold none) and the folder, with system
// calls only, as a signal handler may.
void removeFolder(const char* folder) {
  const int fd = ::open(folder, O_RDONLY | O_DIRECTORY | O_CLOEXEC | O_NOFOLLOW);
  if (fd >= 0) {
    alignas(8) char buf[8192];  // on the stack: a signal may interrupt anything
    for (;;) {
      // (typed: Emscripten's getdents64, for the WebAssembly build of base, takes a dirent*)
      const ssize_t n = ::getdents64(fd, reinterpret_cast<struct dirent64*>(buf), sizeof buf);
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

// Kills and reaps a slot's child, then removes what its path names; system calls only.
void removeSlot(Slot& s) {
  const pid_t child = s.child.load();
  if (child > 0) {
    ::kill(child, SIGKILL);
    while (::waitpid(child, nullptr, 0) < 0 && errno == EINTR) {
    }
    s.child.store(0);
  }
  if (s.folder.load()) {
    removeFolder(s.path);
  } else {
    ::unlink(s.path);
  }
}

extern "C" void removeOnSignal(int sig) {
  g_dying.store(true);
  removeLiveTemporaries();
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  ::sigaction(sig, &dfl, nullptr);
  // Blocked while this handler runs; delivered, with the default action, once it returns.
  ::raise(sig);
}

// A free slot, claimed; -1 when every slot is taken.
int claimSlot() {
  for (int i = 0; i < kTemporarySlots; ++i) {
    int expected = kFree;
    if (g_slots[i].state.compare_exchange_strong(expected, kClaimed)) return i;
  }
  return -1;
}

// Six random letters and digits in place of the six characters at `at`.
void randomName(char* at) {
  static constexpr char kChars[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
  unsigned char bytes[6];
  if (::getrandom(bytes, sizeof bytes, 0) != static_cast<ssize_t>(sizeof bytes)) {
    // No entropy yet (very early boot): the clock and the pid differ enough from run to run.
    const auto seed = static_cast<unsigned long>(::getpid()) * 2654435761u ^
                      static_cast<unsigned long>(::clock());
    for (size_t i = 0; i < sizeof bytes; ++i)
      bytes[i] = static_cast<unsigned char>(seed >> (5 * i));
  }
  for (size_t i = 0; i < sizeof bytes; ++i)
    at[i] = kChars[bytes[i] % (sizeof kChars - 1)];
}

// Registers a fresh name `prefix` + six characters and creates it with `make` (which returns
// false with errno set); the new Temporary, or why not.
template <typename Make>
Result<Temporary> registered(const std::string& prefix, bool folder, Make make, Temporary&& t,
                             std::string& path, int& slot) {
  if (prefix.size() + 6 >= PATH_MAX) return Error{prefix, 0, 0, "the path is too long"};
  slot = claimSlot();
  if (slot < 0) {
    return Error{prefix, 0, 0,
                 "too many temporary files at once (" + std::to_string(kTemporarySlots) + ")"};
  }
  Slot& s = g_slots[slot];
  std::memcpy(s.path, prefix.data(), prefix.size());
  s.path[prefix.size() + 6] = 0;
  s.folder.store(folder);
  s.child.store(0);
  for (int attempt = 0; attempt < 100; ++attempt) {
    randomName(s.path + prefix.size());
    struct stat st;
    if (::lstat(s.path, &st) == 0) continue;  // taken: never register a name that is not ours
    s.state.store(kLive);
    if (g_dying.load()) {
      for (;;)
        ::pause();  // the handler is ending the process and did not see this slot
    }
    if (make(s.path)) {
      path.assign(s.path);
      return std::move(t);
    }
    const int e = errno;
    s.state.store(kClaimed);
    if (e != EEXIST) {
      s.state.store(kFree);
      slot = -1;
      errno = e;
      return Error{prefix + "XXXXXX", 0, 0, std::strerror(e)};
    }
  }
  s.state.store(kFree);
  slot = -1;
  return Error{prefix + "XXXXXX", 0, 0, "cannot find a free temporary name"};
}

}  // namespace

Result<Temporary> Temporary::createFile(const std::string& prefix, int& fd) {
  fd = -1;
  Temporary t;
  t.folder_ = false;
  return registered(
      prefix, false,
      [&fd](const char* p) {
        fd = ::open(p, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
        return fd >= 0;
      },
      std::move(t), t.path_, t.slot_);
}

Result<Temporary> Temporary::createFolder(const std::string& prefix) {
  Temporary t;
  t.folder_ = true;
  return registered(
      prefix, true, [](const char* p) { return ::mkdir(p, 0700) == 0; }, std::move(t), t.path_,
      t.slot_);
}

Temporary::Temporary(Temporary&& other) noexcept
    : path_(std::move(other.path_)), slot_(other.slot_), folder_(other.folder_) {
  other.slot_ = -1;
}

Temporary& Temporary::operator=(Temporary&& other) noexcept {
  if (this != &other) {
    reset();
    path_ = std::move(other.path_);
    slot_ = other.slot_;
    folder_ = other.folder_;
    other.slot_ = -1;
  }
  return *this;
}

Temporary::~Temporary() {
  reset();
}

void Temporary::reset() {
  if (slot_ < 0) return;
  removeSlot(g_slots[slot_]);
  g_slots[slot_].state.store(kFree);
  slot_ = -1;
}

void Temporary::release() {
  if (slot_ < 0) return;
  g_slots[slot_].state.store(kFree);
  slot_ = -1;
}

void Temporary::setChild(pid_t pid) {
  if (slot_ >= 0) g_slots[slot_].child.store(pid);
}

void installTemporaryCleanup() {
  if (g_installed.exchange(true)) return;
  for (const int sig : kSignals) {
    struct sigaction previous {};
    ::sigaction(sig, nullptr, &previous);
    if (previous.sa_handler == SIG_IGN) continue;  // e.g. nohup's SIGHUP, a background SIGINT
    struct sigaction now {};
    now.sa_handler = removeOnSignal;
    sigfillset(&now.sa_mask);  // the other two wait until this one has cleaned up
    now.sa_flags = SA_RESTART;
    ::sigaction(sig, &now, nullptr);
  }
}

int liveTemporaries() {
  int n = 0;
  for (const Slot& s : g_slots)
    n += s.state.load() == kLive ? 1 : 0;
  return n;
}

void removeLiveTemporaries() {
  const int saved = errno;
  for (Slot& s : g_slots) {
    if (s.state.load() == kLive) removeSlot(s);
  }
  errno = saved;
}

}  // namespace toon::base
