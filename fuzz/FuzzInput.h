// Helpers of the fuzz targets: hand a fuzz input to a loader that reads a file.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace jitstar::fuzz {

/** Aborts (a crash libFuzzer reports with the input) when an invariant fails. */
inline void require(bool condition) {
  if (!condition) std::abort();
}

/** Writes the input to this process's scratch file with the given extension (the same
 *  file every call) and returns its path. */
inline std::string writeInput(const std::uint8_t* data, std::size_t size, const char* extension) {
  static const std::string base =
      (std::filesystem::temp_directory_path() / ("jitstar_fuzz_" + std::to_string(::getpid())))
          .string();
  const std::string path = base + extension;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace jitstar::fuzz
