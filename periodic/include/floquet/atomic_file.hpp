// Writing output files so that readers never see a partial file.
//
// A write to `path` lands where a user expects it to:
//  - symbolic links are followed to their final target (the link stays a link);
//  - a regular file (existing or new) is replaced atomically: the content goes to a temporary file
//    in the target's own folder, is flushed with fsync, and is renamed over the target; an existing
//    target keeps its permission bits (and, for root, its owner); a new one gets 0666 minus umask;
//  - a FIFO or a device (/dev/stdout, /dev/null, /dev/full, a terminal) is written directly, since
//    renaming over it would replace it with a regular file;
//  - a folder is refused.
// Every failure (no permission, ENOSPC, EIO on write, fsync or close) throws InputError naming the
// path and the system's reason, and no temporary file is left behind.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace floquet {

// The file a write to `path` reaches: symbolic links followed (up to 40) to their final target,
// which need not exist yet. Throws InputError for a link loop.
std::filesystem::path resolve_output_path(const std::filesystem::path& path);

// One output being written: opened (temporary created, or FIFO/device opened) by the constructor,
// filled by write(), put in place by commit(); destroyed without commit(), it removes its
// temporary and leaves the target untouched.
class StagedFile {
 public:
  explicit StagedFile(const std::filesystem::path& path);
  ~StagedFile();
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;

  void write(std::string_view content);
  // Flushes (fsync) and closes the file: the step that reports a full disk. commit() calls it.
  void flush();
  // flush(), then renames the temporary over the target (a direct write is only closed).
  void commit();
  bool direct() const { return direct_; }
  const std::filesystem::path& target() const { return target_; }

 private:
  [[noreturn]] void fail(const std::string& what);
  void open_temporary(const std::filesystem::path& folder);
  void discard() noexcept;
  std::filesystem::path requested_, target_;
  std::string temporary_;
  int fd_ = -1;
  int registry_slot_ = -1;
  bool direct_ = false, keep_mode_ = false;
  unsigned mode_ = 0, owner_ = 0, group_ = 0;
};

// StagedFile(path) + write(content) + commit().
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// Several files as one: every one is staged first and they are renamed into place only when all
// were written, so a failure (or an interruption, see remove_staged_files_now) leaves none of them
// new.
void write_files_atomically(
    const std::vector<std::pair<std::filesystem::path, std::string>>& files);

// Removes the temporary file of every StagedFile alive in the process. Async-signal-safe (unlink
// on names kept in a fixed table of lock-free slots): a program's SIGINT/SIGTERM handler calls it
// so that an interrupted write leaves nothing behind. This table is the one piece of global
// mutable state in the library; a signal handler has no other way to find the names.
void remove_staged_files_now() noexcept;

}  // namespace floquet
