// gsp simulate's --out (prepareOutputDirectory): any relative path below
// the fuzzer's working directory is either refused with std::invalid_argument
// or left as a directory gsp can write into. Absolute paths and ".." are
// skipped so the fuzzer never creates directories elsewhere.
#include "simulate_flags.h"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path(reinterpret_cast<const char*>(data), size);
  if (size > 200 || path.find('\0') != std::string::npos || (!path.empty() && path[0] == '/') ||
      path.find("..") != std::string::npos || path.find('~') != std::string::npos)
    return 0;
  const std::string below = "fuzz-out/" + path;
  try {
    gsp::app::prepareOutputDirectory(below);
    std::error_code ec;
    if (!std::filesystem::is_directory(below, ec) || ::access(below.c_str(), W_OK | X_OK) != 0) std::abort();
  } catch (const std::invalid_argument&) {
  }
  try {
    gsp::app::prepareOutputDirectory(path.empty() ? std::string() : "fuzz-out/" + path + "/");
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
