#include "floquet/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "floquet/errors.hpp"
#include "staged_file_registry.hpp"

namespace floquet {
namespace {

// "what: strerror(errno)", built with append(): GCC 12 reports a false -Wrestrict on operator+.
std::string system_reason(const char* what, int error) {
  std::string reason(what);
  reason.append(": ").append(std::strerror(error));
  return reason;
}

bool is_direct_target(const struct stat& s) {
  return S_ISFIFO(s.st_mode) || S_ISCHR(s.st_mode) || S_ISBLK(s.st_mode) || S_ISSOCK(s.st_mode);
}

}  // namespace

std::filesystem::path resolve_output_path(const std::filesystem::path& path) {
  std::filesystem::path current = path;
  for (int hop = 0; hop < 40; ++hop) {
    std::error_code error;
    if (!std::filesystem::is_symlink(std::filesystem::symlink_status(current, error)))
      return current;
    const std::filesystem::path link = std::filesystem::read_symlink(current, error);
    if (error) return current;
    current = link.is_absolute() ? link : current.parent_path() / link;
  }
  throw InputError(path.string(), "", "too many levels of symbolic links");
}

StagedFile::StagedFile(const std::filesystem::path& path)
    : requested_(path), target_(resolve_output_path(path)) {
  struct stat existing {};
  const bool exists = ::stat(target_.c_str(), &existing) == 0;
  if (exists && S_ISDIR(existing.st_mode)) fail("is a folder, not a file");
  if (exists && is_direct_target(existing)) {
    // A FIFO or device: renaming over it would replace it with a regular file.
    direct_ = true;
    fd_ = ::open(target_.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd_ < 0) fail(system_reason("cannot open it for writing", errno));
    return;
  }
  if (exists) {
    keep_mode_ = true;
    mode_ = existing.st_mode & 07777;
    owner_ = existing.st_uid;
    group_ = existing.st_gid;
  }
  open_temporary(target_.has_parent_path() ? target_.parent_path() : ".");
}

// A hidden name next to the target, ".NAME.tmp-PID-K", registered before it is created so that a
// signal handler can always remove it; O_EXCL makes the name ours (K counts past existing names).
void StagedFile::open_temporary(const std::filesystem::path& folder) {
  // append(), not operator+: GCC 12 reports a false -Wrestrict on the latter.
  std::string hidden(".");
  hidden.append(target_.filename().string()).append(".tmp-").append(std::to_string(::getpid()));
  const std::string stem = (folder / hidden).string() + "-";
  for (int k = 0; k < 1000; ++k) {
    temporary_ = stem + std::to_string(k);
    registry_slot_ = detail::register_staged_name(temporary_.c_str());
    // 0666 so that the umask decides a new file's mode, as for any program creating a file.
    fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ >= 0) return;
    const int error = errno;
    detail::release_staged_name(registry_slot_);
    registry_slot_ = -1;
    temporary_.clear();
    if (error != EEXIST) fail(system_reason("cannot create a file there", error));
  }
  fail("cannot create a file there: every temporary name is taken");
}

StagedFile::~StagedFile() {
  discard();
}

void StagedFile::discard() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
  temporary_.clear();
  detail::release_staged_name(registry_slot_);
  registry_slot_ = -1;
}

void StagedFile::fail(const std::string& what) {
  discard();
  throw InputError(requested_.string(), "", what);
}

void StagedFile::write(std::string_view content) {
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd_, content.data() + written, content.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(system_reason("write failed", n < 0 ? errno : ENOSPC));
    written += static_cast<std::size_t>(n);
  }
}

void StagedFile::flush() {
  if (fd_ < 0) return;
  if (direct_) {
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail(system_reason("close failed", errno));
    return;
  }
  // Delayed allocation reports a full disk only here: both results are checked.
  if (::fsync(fd_) != 0) fail(system_reason("fsync failed", errno));
  if (keep_mode_) {
    if (::geteuid() == 0 && ::fchown(fd_, owner_, group_) != 0) {
      // Best effort: a file system without owners (vfat) keeps the writer's.
    }
    if (::fchmod(fd_, mode_) != 0) fail(system_reason("cannot keep the file's mode", errno));
  }
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail(system_reason("close failed", errno));
}

void StagedFile::commit() {
  flush();
  if (direct_) return;
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0)
    fail(system_reason("cannot rename the finished file into place", errno));
  temporary_.clear();
  detail::release_staged_name(registry_slot_);
  registry_slot_ = -1;
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  StagedFile file(path);
  file.write(content);
  file.commit();
}

void write_files_atomically(
    const std::vector<std::pair<std::filesystem::path, std::string>>& files) {
  std::vector<std::unique_ptr<StagedFile>> staged;
  for (const auto& [path, content] : files) {
    staged.push_back(std::make_unique<StagedFile>(path));
    staged.back()->write(content);
  }
  for (const std::unique_ptr<StagedFile>& file : staged)
    file->flush();
  for (const std::unique_ptr<StagedFile>& file : staged)
    file->commit();
}

}  // namespace floquet
