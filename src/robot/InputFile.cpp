#include "robot/InputFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "jitstar/Robot.h"

namespace jitstar {

namespace {

/** Closes the descriptor on every path out of readInputFile. */
struct FileDescriptor {
  int fd{-1};
  ~FileDescriptor() {
    if (fd >= 0) ::close(fd);
  }
};

std::string mebibytes(std::size_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

}  // namespace

std::string readInputFile(const std::string& path, const std::string& what) {
  const std::string name = what + " '" + path + "'";
  if (path.empty()) throw InputFileError("cannot read " + what + ": the path is empty");
  // O_NONBLOCK: opening a FIFO without a writer must not wait; regular files ignore it.
  FileDescriptor f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (f.fd < 0) throw InputFileError("cannot read " + name + ": " + std::strerror(errno));
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) {
    throw InputFileError("cannot read " + name + ": " + std::strerror(errno));
  }
  if (S_ISDIR(st.st_mode)) throw InputFileError(name + " is a directory, not a file");
  if (!S_ISREG(st.st_mode)) {
    throw InputFileError(name + " is not a regular file (a device, FIFO or socket)");
  }
  const std::string tooLarge =
      name + " is larger than the " + mebibytes(kMaxInputFileBytes) + " limit for input files";
  if (static_cast<std::uint64_t>(st.st_size) > kMaxInputFileBytes) throw InputFileError(tooLarge);
  // Read until end of file rather than trusting st_size: the file may change meanwhile.
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(f.fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputFileError("cannot read " + name + ": " + std::strerror(errno));
    }
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > kMaxInputFileBytes) {
      throw InputFileError(tooLarge);
    }
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

}  // namespace jitstar
