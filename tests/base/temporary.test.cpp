// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/base/temporary.h"

#include <doctest/doctest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <vector>

#include "temp_dir.h"
#include "toon/base/atomic_file.h"

using namespace toon::base;
using toon::test::readText;
using toon::test::TempDir;
using toon::test::writeText;
namespace fs = std::filesystem;

namespace {

size_t entries(const fs::path& dir) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    (void)e;
    ++n;
  }
  return n;
}

}  // namespace

TEST_CASE("Temporary: a file and a folder are registered until their owner removes them") {
  TempDir dir("temporary-own");
  const int before = liveTemporaries();
  {
    int fd = -1;
    auto file = Temporary::createFile(dir / "a.txt.tmp-", fd);
    REQUIRE(file.ok());
    REQUIRE(fd >= 0);
    ::close(fd);
    CHECK(file.value().path().size() == (dir / "a.txt.tmp-").size() + 6);
    CHECK(fs::is_regular_file(file.value().path()));
    struct stat st {};
    REQUIRE(::stat(file.value().path().c_str(), &st) == 0);
    CHECK((st.st_mode & 07777) == 0600);
    auto folder = Temporary::createFolder(dir / ".frames.tmp-");
    REQUIRE(folder.ok());
    writeText(folder.value().path() + "/frame_00000.png", "x");
    CHECK(liveTemporaries() == before + 2);
  }
  CHECK(liveTemporaries() == before);
  CHECK(entries(dir.path) == 0);
}

TEST_CASE("Temporary: released, it stays where it was renamed and its slot is free") {
  TempDir dir("temporary-release");
  int fd = -1;
  auto file = Temporary::createFile(dir / "b.txt.tmp-", fd);
  REQUIRE(file.ok());
  ::close(fd);
  REQUIRE(::rename(file.value().path().c_str(), (dir / "b.txt").c_str()) == 0);
  file.value().release();
  CHECK(liveTemporaries() == 0);
  CHECK(fs::exists(dir / "b.txt"));
}

TEST_CASE("Temporary: the table is bounded, and a full one refuses") {
  TempDir dir("temporary-full");
  std::vector<Temporary> held;
  for (int i = 0; i < kTemporarySlots; ++i) {
    auto t = Temporary::createFolder(dir / "t.tmp-");
    REQUIRE(t.ok());
    held.push_back(std::move(t.value()));
  }
  auto more = Temporary::createFolder(dir / "t.tmp-");
  REQUIRE_FALSE(more.ok());
  CHECK(more.error().text().find("too many temporary files") != std::string::npos);
  // writeFileAtomic shares the table, and says so rather than writing unregistered.
  CHECK_FALSE(writeFileAtomic(dir / "c.txt", "x").ok());
  held.pop_back();
  CHECK(writeFileAtomic(dir / "c.txt", "x").ok());
}

TEST_CASE("Temporary: a path too long and a missing folder are refused") {
  int fd = -1;
  CHECK_FALSE(Temporary::createFile(std::string(5000, 'a'), fd).ok());
  auto missing = Temporary::createFile("/nonexistent-toonface/x.tmp-", fd);
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().text().find("No such file") != std::string::npos);
  CHECK(liveTemporaries() == 0);
}

TEST_CASE("removeLiveTemporaries: removes files and folders (with their files) in place") {
  TempDir dir("temporary-remove");
  int fd = -1;
  auto file = Temporary::createFile(dir / "d.tmp-", fd);
  REQUIRE(file.ok());
  ::close(fd);
  auto folder = Temporary::createFolder(dir / ".e.tmp-");
  REQUIRE(folder.ok());
  writeText(folder.value().path() + "/audio.wav", "x");
  writeText(dir / "keep.txt", "mine");
  removeLiveTemporaries();
  CHECK(entries(dir.path) == 1);
  CHECK(readText(dir / "keep.txt") == "mine");
}

TEST_CASE(
    "installTemporaryCleanup: each signal removes the temporaries and ends the process by it") {
  for (const int sig : {SIGTERM, SIGINT, SIGHUP}) {
    CAPTURE(sig);
    TempDir dir("temporary-signal");
    writeText(dir / "take.wav", "the old take");
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      ::signal(sig, SIG_DFL);  // as a shell leaves it for a foreground command
      installTemporaryCleanup();
      int fd = -1;
      auto file = Temporary::createFile(dir / "take.wav.tmp-", fd);
      auto folder = Temporary::createFolder(dir / ".take.mp4.tmp-");
      if (!file.ok() || !folder.ok()) ::_exit(3);
      // A child that the folder's removal kills first (ffmpeg in the video writer).
      const pid_t child = ::fork();
      if (child == 0) {
        ::pause();
        ::_exit(0);
      }
      folder.value().setChild(child);
      writeText(folder.value().path() + "/audio.wav", "part");
      ::raise(sig);
      ::_exit(4);  // not reached: the signal ends the process
    }
    int status = 0;
    REQUIRE(::waitpid(pid, &status, 0) == pid);
    REQUIRE(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == sig);
    CHECK(entries(dir.path) == 1);
    CHECK(readText(dir / "take.wav") == "the old take");
  }
}

TEST_CASE("installTemporaryCleanup: a signal ignored before stays ignored") {
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::signal(SIGHUP, SIG_IGN);
    installTemporaryCleanup();
    ::raise(SIGHUP);
    ::_exit(7);
  }
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 7);
}
