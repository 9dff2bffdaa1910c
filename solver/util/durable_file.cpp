#include "solver/util/durable_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace bubblebed {
namespace {

[[noreturn]] void fail(const std::string& what, const std::string& doing, const std::string& path,
                       int error, const std::string& tmp) {
  if (!tmp.empty()) ::unlink(tmp.c_str());
  throw FileWriteError("cannot " + doing + " " + what + " " + path + ": " + std::strerror(error));
}

}  // namespace

void write_file_durably(const std::string& path, std::string_view bytes, const std::string& what) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(what, "create", tmp, errno, "");
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int e = n < 0 ? errno : ENOSPC;
      ::close(fd);
      fail(what, "write", tmp, e, tmp);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int e = errno;
    ::close(fd);
    fail(what, "write", tmp, e, tmp);
  }
  if (::close(fd) != 0) fail(what, "write", tmp, errno, tmp);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail(what, "rename " + tmp + " to", path, errno, tmp);
}

}  // namespace bubblebed
