#pragma once
/// One process per output folder: an exclusive flock(2) on a lock file in the folder, held for
/// the lifetime of a FolderLock. The lock file holds the owner's pid, so that a second process
/// can say who holds it; the kernel releases the lock when the owner exits, even by SIGKILL.

#include <filesystem>
#include <string>

namespace wearlab::study {

/// An exclusive lock on a folder (the file `lock` inside it).
class FolderLock {
 public:
  /// Takes the lock without waiting. Throws std::invalid_argument naming the folder, the lock
  /// file and the holder's pid when another open lock holds it, and naming the file and the
  /// system error when the lock file cannot be created.
  explicit FolderLock(const std::filesystem::path& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  /// The lock file.
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace wearlab::study
