// Whole-file writing that never leaves a half-written file behind.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <sys/types.h>

#include <string>
#include <string_view>

#include "toon/base/result.h"

namespace toon::base {

// What a save to a path replaces.
struct SaveTarget {
  std::string path;     // the path given, or the canonical path a symbolic link there leads to
  bool exists = false;  // whether something is there now (a regular file, or a folder for folders)
  mode_t mode = 0;      // the permission bits it has, or 0666 (0777 for a folder) less the umask
};

// Where a save of a regular file (or, with `folder`, of a folder) to `path` goes: a symbolic link
// is followed to what it leads to (a link whose target cannot be reached is refused), and what is
// there must be a regular file (a folder): a folder, a device, a FIFO or a socket is refused, and
// nothing is touched. Fails naming `path`, with the system's reason where there is one.
Result<SaveTarget> saveTarget(const std::string& path, bool folder = false);

// Writes `bytes` to a temporary file beside `path`, flushes it to disk, then renames it over
// `path`, so a reader sees the old file or the new one, never a part. A file replaced keeps its
// permission bits (a 0600 file stays 0600); a new one gets 0666 less the umask. Where `path` is a
// symbolic link, the file it leads to is replaced and the link is kept (a link whose target cannot
// be reached is refused); a folder, device or FIFO at `path` is refused. The temporary
// ("TARGET.tmp-XXXXXX") is registered in base::Temporary's table, so a signal removes it too
// (toon/base/temporary.h). Fails with the system's reason.
Status writeFileAtomic(const std::string& path, std::string_view bytes);

}  // namespace toon::base
