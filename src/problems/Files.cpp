// Safe input and output files (see include/jitstar/Files.h).
#include "jitstar/Files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace jitstar {
namespace {

constexpr std::size_t kReadChunk = 1 << 16;
/** Keeps "." + name + ".XXXXXX" within the 255 bytes a file name may have. */
constexpr std::size_t kMaxTempStem = 200;

std::string quoted(const std::string& path) { return "'" + printable(path) + "'"; }

std::string errnoText() { return std::strerror(errno); }

/** Closes a descriptor on every path out of a scope. */
struct Fd {
  int fd{-1};
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

std::string kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  return "not a regular file";
}

fs::path folderOf(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

/** An exclusively created, empty temporary file beside path; returns its name and
 *  descriptor (mode 0600 until fchmod). */
std::pair<std::string, int> makeTemporary(const std::string& path, const std::string& what) {
  std::string stem = fs::path(path).filename().string();
  if (stem.size() > kMaxTempStem) stem.resize(kMaxTempStem);
  std::string name = (folderOf(path) / ("." + stem + ".XXXXXX")).string();
  std::vector<char> buffer(name.begin(), name.end());
  buffer.push_back('\0');
  const int fd = ::mkstemp(buffer.data());
  if (fd < 0) {
    throw FileError(what + " " + quoted(path) + ": cannot create a file in its folder " +
                    quoted(folderOf(path).string()) + ": " + errnoText());
  }
  return {std::string(buffer.data()), fd};
}

/** The target must be absent or a regular file; its folder must exist. */
void checkTarget(const std::string& path, const std::string& what) {
  if (path.empty()) throw FileError(what + ": the file name is empty");
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0) {
    if (!S_ISREG(st.st_mode)) {
      throw FileError(what + " " + quoted(path) + " is " + kindOf(st.st_mode) +
                      ": refusing to replace it (give a regular file)");
    }
    return;
  }
  if (errno != ENOENT) throw FileError(what + " " + quoted(path) + ": " + errnoText());
  const fs::path folder = folderOf(path);
  struct stat dir {};
  if (::stat(folder.c_str(), &dir) != 0) {
    throw FileError(what + " " + quoted(path) + ": its folder " + quoted(folder.string()) +
                    " does not exist (" + errnoText() + ")");
  }
  if (!S_ISDIR(dir.st_mode)) {
    throw FileError(what + " " + quoted(path) + ": " + quoted(folder.string()) +
                    " is not a folder");
  }
}

}  // namespace

std::string readInputFile(const std::string& path, std::size_t maxBytes, const std::string& what) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below.
  Fd in{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (in.fd < 0) throw FileError("cannot open " + what + " " + quoted(path) + ": " + errnoText());
  struct stat st {};
  if (::fstat(in.fd, &st) != 0) {
    throw FileError("cannot read " + what + " " + quoted(path) + ": " + errnoText());
  }
  if (!S_ISREG(st.st_mode)) {
    throw FileError(what + " " + quoted(path) + " is " + kindOf(st.st_mode) +
                    ", not a regular file");
  }
  const auto tooLarge = [&] {
    return FileError(what + " " + quoted(path) + " is larger than the limit of " +
                     std::to_string(maxBytes) + " bytes");
  };
  if (static_cast<unsigned long long>(st.st_size) > maxBytes) throw tooLarge();
  std::string text;
  std::vector<char> chunk(kReadChunk);
  for (;;) {
    const ssize_t n = ::read(in.fd, chunk.data(), chunk.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      throw FileError("cannot read " + what + " " + quoted(path) + ": " + errnoText());
    }
    if (n == 0) break;
    text.append(chunk.data(), static_cast<std::size_t>(n));
    if (text.size() > maxBytes) throw tooLarge();  // it grew while being read
  }
  return text;
}

void checkOutputFile(const std::string& path, const std::string& what) {
  checkTarget(path, what);
  // The folder is writable if a file can be created in it (access() is not enough:
  // read-only file systems, ACLs).
  const auto [tmp, fd] = makeTemporary(path, what);
  ::close(fd);
  ::unlink(tmp.c_str());
}

void writeFileAtomically(const std::string& path, const std::string& text,
                         const std::string& what) {
  checkTarget(path, what);
  const auto [tmp, fd] = makeTemporary(path, what);
  Fd out{fd};
  const auto fail = [&, tmp = tmp](const std::string& doing) {
    const std::string err = errnoText();
    ::unlink(tmp.c_str());
    return FileError(what + " " + quoted(path) + ": cannot " + doing + ": " + err);
  };
  // mkstemp creates mode 0600; give the file the mode an ordinary creation would.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  if (::fchmod(out.fd, 0666 & ~mask) != 0) throw fail("set its permissions");
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(out.fd, text.data() + written, text.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw fail("write it");
    }
    written += static_cast<std::size_t>(n);
  }
  const int closed = ::close(out.fd);
  out.fd = -1;
  if (closed != 0) throw fail("write it");
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw fail("replace it");
}

bool sameFile(const std::string& a, const std::string& b) {
  struct stat sa {
  }, sb{};
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0) {
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  }
  std::error_code ea, eb;
  const fs::path ca = fs::weakly_canonical(fs::absolute(a, ea), ea);
  const fs::path cb = fs::weakly_canonical(fs::absolute(b, eb), eb);
  return !ea && !eb && ca == cb;
}

std::string printable(const std::string& text) {
  static const char* kHex = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  const auto escape = [&](unsigned char c) {
    out += "\\x";
    out += kHex[c >> 4];
    out += kHex[c & 0xf];
  };
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      if (c < 0x20 || c == 0x7f) {
        escape(c);
      } else {
        out += static_cast<char>(c);
      }
      ++i;
      continue;
    }
    // A UTF-8 sequence: its length from the lead byte, continuation bytes 10xxxxxx.
    const std::size_t length = (c >= 0xc2 && c <= 0xdf)   ? 2
                               : (c >= 0xe0 && c <= 0xef) ? 3
                               : (c >= 0xf0 && c <= 0xf4) ? 4
                                                          : 0;
    bool valid = length > 0 && i + length <= text.size();
    for (std::size_t k = 1; valid && k < length; ++k) {
      valid = (static_cast<unsigned char>(text[i + k]) & 0xc0) == 0x80;
    }
    // U+0080..U+009F (C1 controls, e.g. the one-byte CSI) are encoded as C2 80..C2 9F.
    const bool c1 = valid && c == 0xc2 && static_cast<unsigned char>(text[i + 1]) < 0xa0;
    if (!valid || c1) {
      escape(c);
      ++i;
      continue;
    }
    out.append(text, i, length);
    i += length;
  }
  return out;
}

}  // namespace jitstar
