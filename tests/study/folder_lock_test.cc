#include "study/folder_lock.h"

#include <csignal>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

namespace wearlab::study {
namespace {

namespace fs = std::filesystem;

fs::path folder(const std::string& name) {
  const fs::path p =
      fs::path(WEARLAB_TEST_TMP) / "folder_lock" / (name + "-" + std::to_string(getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string error_of_locking(const fs::path& dir) {
  try {
    FolderLock second(dir);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// a second lock on a held folder fails naming the holder's pid; released, the folder locks again
TEST(FolderLock, SecondLockNamesTheHolderAndReleaseFreesIt) {
  const fs::path dir = folder("same");
  {
    const FolderLock first(dir);
    const std::string e = error_of_locking(dir);
    EXPECT_NE(e.find("pid " + std::to_string(getpid())), std::string::npos) << e;
    EXPECT_NE(e.find((dir / "lock").string()), std::string::npos) << e;
  }
  EXPECT_EQ(error_of_locking(dir), "");
}

// a lock held by another process names that process; killed with SIGKILL, it frees the folder
TEST(FolderLock, KilledHolderReleasesTheFolder) {
  const fs::path dir = folder("fork");
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const FolderLock held(dir);
    const char byte = 'x';
    if (write(ready[1], &byte, 1) != 1) _exit(1);
    pause();
    _exit(0);
  }
  char byte = 0;
  ASSERT_EQ(read(ready[0], &byte, 1), 1);
  const std::string e = error_of_locking(dir);
  EXPECT_NE(e.find("pid " + std::to_string(child)), std::string::npos) << e;
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  EXPECT_EQ(error_of_locking(dir), "");
  close(ready[0]);
  close(ready[1]);
}

}  // namespace
}  // namespace wearlab::study
