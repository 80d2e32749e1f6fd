#include "floquet/atomic_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "floquet/errors.hpp"

namespace floquet {
namespace {

// "what: strerror(errno)", built with append(): GCC 12 reports a false -Wrestrict on operator+.
std::string system_reason(const char* what) {
  std::string reason(what);
  reason.append(": ").append(std::strerror(errno));
  return reason;
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
  std::string hidden_name(".");
  hidden_name.append(path.filename().string()).append(".tmp-XXXXXX");
  std::string pattern = (folder / hidden_name).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0)
    throw InputError(path.string(), "",
                     std::string("cannot create a file there: ") + std::strerror(errno));
  const std::string temporary(name.data());
  auto fail = [&](const std::string& why) {
    ::close(fd);
    std::remove(temporary.c_str());
    throw InputError(path.string(), "", why);
  };
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(system_reason("write failed"));
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) fail(system_reason("fsync failed"));
  // mkstemp creates 0600; outputs are ordinary files.
  ::fchmod(fd, 0644);
  if (::close(fd) != 0) {
    std::remove(temporary.c_str());
    throw InputError(path.string(), "", "close failed");
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string why = system_reason("cannot rename the finished file into place");
    std::remove(temporary.c_str());
    throw InputError(path.string(), "", why);
  }
}

}  // namespace floquet
