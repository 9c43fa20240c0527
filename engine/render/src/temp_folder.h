// A private folder for the files a render makes on its way to a target, gone however it ends.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <sys/types.h>

#include <memory>
#include <string>

#include "toon/fap/result.h"

namespace toon::render {

// A folder made by mkdtemp (mode 0700) beside a target, on the target's file system so that a
// finished file renames into place. Destroying it removes the files in it and the folder (it is
// meant for plain files, no subfolders). So does SIGINT, SIGTERM or SIGHUP: a handler kills and
// reaps the registered child, empties and removes every live TempFolder, then lets the signal
// take its course (the handler that was there before, or the default: the process ends by the
// signal). Signals that were ignored when the first folder was made stay ignored. At most 8
// folders live at once.
class TempFolder {
 public:
  // A folder ".NAME.tmp-XXXXXX" beside `target` (NAME its file name); fails naming the target.
  static fap::Result<std::unique_ptr<TempFolder>> create(const std::string& target);
  ~TempFolder();
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  const std::string& path() const { return path_; }
  // The path of the file `name` in the folder.
  std::string file(const std::string& name) const;
  // A child process (ffmpeg) that a signal kills and reaps before the files go; 0 for none.
  void setChild(pid_t pid);

 private:
  TempFolder() = default;
  std::string path_;
  int slot_ = -1;
};

}  // namespace toon::render
