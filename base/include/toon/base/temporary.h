// The registry of temporaries: files and folders made beside a target on their way to replacing
// it, removed by their owner, and by a signal handler when SIGINT, SIGTERM or SIGHUP ends the
// process first.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <sys/types.h>

#include <string>

#include "toon/base/result.h"

namespace toon::base {

// How many temporaries may live at once in a process (each holds one slot of PATH_MAX bytes).
inline constexpr int kTemporarySlots = 64;

// A temporary file or folder, registered in a fixed table before it is created and until it is
// renamed into place (release) or removed (the destructor), so that the handler installed by
// installTemporaryCleanup removes it on a signal. Move-only; a folder is removed with the files in
// it (one level: temporaries hold no subfolders).
class Temporary {
 public:
  // Creates a new file `prefix` + six random letters or digits (O_EXCL, mode 0600) and opens it for
  // writing: `fd` (close-on-exec) is the caller's to close. Fails with the system's reason, or when
  // kTemporarySlots temporaries live already or the path is PATH_MAX bytes or longer.
  static Result<Temporary> createFile(const std::string& prefix, int& fd);
  // Creates a new folder `prefix` + six random letters or digits, mode 0700; fails as createFile.
  static Result<Temporary> createFolder(const std::string& prefix);

  Temporary(Temporary&& other) noexcept;
  Temporary& operator=(Temporary&& other) noexcept;
  Temporary(const Temporary&) = delete;
  Temporary& operator=(const Temporary&) = delete;
  // Kills and reaps the child still set, removes what is at path() unless released, frees the slot.
  ~Temporary();

  // The temporary's path (prefix + the six characters chosen).
  const std::string& path() const { return path_; }
  // Frees the slot without removing anything: for after the temporary was renamed into place.
  void release();
  // A child process (ffmpeg writing into a folder) that the handler kills (SIGKILL) and reaps
  // before it removes the folder; 0 for none.
  void setChild(pid_t pid);

 private:
  Temporary() = default;
  // What the destructor does; the Temporary is then empty.
  void reset();
  std::string path_;
  int slot_ = -1;
  bool folder_ = false;
};

// Installs, once per process, the handler of SIGINT, SIGTERM and SIGHUP: it kills and reaps the
// registered children, removes every registered temporary, and ends the process by the same
// signal with its default action (so a shell sees exit status 128 + the signal). A signal ignored
// when this is called (nohup, a background job's SIGINT) stays ignored. Programs that save call it
// first thing in main; without it temporaries are still removed by their owners, not on a signal.
void installTemporaryCleanup();

// How many temporaries are registered now.
int liveTemporaries();

// Removes every registered temporary now (what the handler does, with system calls only, without
// ending the process); slots stay registered until their owners go. For tests.
void removeLiveTemporaries();

}  // namespace toon::base
