// Reading files named by untrusted input: regular files only, never more than a cap, and — for
// files named inside other files — only inside the naming file's folder.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

#include "toon/base/result.h"

namespace toon::base {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

// The whole of the regular file at `path` (symbolic links followed), at most `max_bytes` bytes.
// Folders, FIFOs, sockets and devices are refused without being read (a FIFO is never opened, so
// nothing waits for a writer), and so is a file larger than the cap, before anything is allocated
// for it. Errors name `path` and say why ("is a folder, not a file", "is 5000000000 bytes; at most
// 268435456 are read", the system's reason).
Result<std::string> readFileBounded(const std::string& path, size_t max_bytes);

// The regular file at `path` opened for reading (binary), for readers that stream it in chunks;
// refuses what readFileBounded refuses, except that the size is the caller's to bound.
Result<FilePtr> openRegularFile(const std::string& path);

// Where the file that `relative` names lies, when a file in `folder` names it (a glTF URI, an .anim
// key, a curve set's pose): the canonical path of a regular file inside `folder` or below it.
// Refused, with a message that says why (the returned Error's file is `relative`): an empty name,
// an absolute path, a ".." part, a name whose canonical path (symbolic links followed) leaves the
// folder's canonical path, a missing file, or anything but a regular file. `folder` empty means
// the current folder.
Result<std::string> resolveInside(const std::string& folder, std::string_view relative);

// The folder part of `path` ("a/b/c.glb" → "a/b", "c.glb" → ""), as resolveInside takes it.
std::string folderOf(const std::string& path);

}  // namespace toon::base
