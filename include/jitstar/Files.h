// Reading input files and writing output files safely: inputs are regular files of a
// bounded size (a FIFO or /dev/zero given as a problem would hang or grow without
// bound), outputs are replaced atomically through an exclusively created temporary file
// in the target's folder and are never a symlink, FIFO, device or folder, and text from
// files is shown on a terminal with its control characters escaped.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace jitstar {

/** An input or output file that cannot be used; what() names the file and the reason. */
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** The contents of a regular file of at most maxBytes. `what` names the file's role in
 *  messages ("problem file"). Throws FileError for anything else (missing, a folder, a
 *  FIFO or device, larger than maxBytes). */
std::string readInputFile(const std::string& path, std::size_t maxBytes, const std::string& what);

/** Checks, before any work is done, that path can be written by writeFileAtomically: a
 *  non-empty name whose folder exists and is writable (probed with a temporary file that
 *  is removed at once), naming nothing or a regular file (not a symlink, FIFO, socket,
 *  device or folder). Throws FileError naming `what` (e.g. "--out"). */
void checkOutputFile(const std::string& path, const std::string& what);

/** Writes text to path: a temporary file created exclusively (mkstemp) in the target's
 *  folder, then renamed over the target, so readers never see a partial file and no
 *  file planted beside the target is followed. Refuses the targets that checkOutputFile
 *  refuses. Throws FileError. */
void writeFileAtomically(const std::string& path, const std::string& text,
                         const std::string& what = "output file");

/** Whether two paths name the same file: the same device and inode when both exist,
 *  otherwise the same absolute path after resolving symlinks and "..". */
bool sameFile(const std::string& a, const std::string& b);

/** Text for a terminal: control characters (C0, DEL, C1) and bytes that are not UTF-8
 *  are shown as \xNN, so that no escape sequence or NUL byte from a file reaches the
 *  terminal raw. */
std::string printable(const std::string& text);

}  // namespace jitstar
