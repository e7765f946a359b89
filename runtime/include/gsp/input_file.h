// Reading what a user names as input (robot, scenario and motion files,
// stdin): only regular files, bounded in size, never blocking on a FIFO or a
// device, so a wrong path is a clear error, not a hang or an exhausted memory.
#pragma once

#include <cstddef>
#include <istream>
#include <optional>
#include <string>

namespace gsp {

constexpr std::size_t kMaxTextFileBytes = std::size_t(16) << 20;      // robot and scenario files, a dynamics request
constexpr std::size_t kMaxMotionFileBytes = std::size_t(1024) << 20;  // a recorded motion CSV (about 10^7 rows)

// The content of `path` when it is a regular file of at most `max_bytes`;
// otherwise nullopt and `problem` says why ("is a FIFO, not a regular file",
// "is 2.1 GB, more than the 1 GB limit", "the path holds a NUL byte", the
// OS's reason for open or read).
std::optional<std::string> readInputFile(const std::string& path, std::size_t max_bytes, std::string& problem);

// All of `in` up to `max_bytes`; nullopt with `problem` set when there is
// more (stdin from /dev/zero ends here, not in the allocator).
std::optional<std::string> readBoundedStream(std::istream& in, std::size_t max_bytes, std::string& problem);

// "16 MiB" for the limits above, for the help and the messages.
std::string byteSizeText(std::size_t bytes);

}  // namespace gsp
