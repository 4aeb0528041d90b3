// Replays inputs through a fuzz target without libFuzzer: the normal build links every
// target with this main and runs it on the target's seed corpus as a test, so the targets
// keep compiling and every input kept in fuzz/corpus/ (real files and past crashes) stays
// a regression test. Arguments: files or directories of inputs; arguments starting with
// '-' (libFuzzer flags such as -runs=0) are ignored, so one command line serves both.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

std::vector<std::filesystem::path> inputsOf(const std::filesystem::path& path) {
  std::vector<std::filesystem::path> inputs;
  if (std::filesystem::is_directory(path)) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(path)) {
      if (entry.is_regular_file()) inputs.push_back(entry.path());
    }
    std::sort(inputs.begin(), inputs.end());
  } else if (std::filesystem::is_regular_file(path)) {
    inputs.push_back(path);
  } else {
    throw std::runtime_error("no such input file or directory: " + path.string());
  }
  return inputs;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::size_t replayed = 0;
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (!arg.empty() && arg[0] == '-') continue;
      for (const auto& input : inputsOf(arg)) {
        std::ifstream in(input, std::ios::binary);
        const std::vector<char> bytes{std::istreambuf_iterator<char>(in),
                                      std::istreambuf_iterator<char>()};
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        ++replayed;
      }
    }
    if (replayed == 0) {
      std::cerr << "error: no inputs replayed (give files or directories)\n";
      return 2;
    }
    std::cout << "replayed " << replayed << " inputs\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
}
