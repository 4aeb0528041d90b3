// Reading robot, SRDF, scene and request files with a size limit.
#pragma once

#include <stdexcept>
#include <string>

namespace jitstar {

/** Thrown by readInputFile; the loaders rethrow it as their own error type. */
class InputFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** The whole text of a regular file of at most kMaxInputFileBytes (Robot.h). A directory,
 *  device, FIFO or socket is refused without reading it (`/dev/zero` would never end, a
 *  FIFO would block), and so is a file that grows past the limit while it is read.
 *  `what` names the kind of file in messages ("scene", "URDF"). */
std::string readInputFile(const std::string& path, const std::string& what);

}  // namespace jitstar
