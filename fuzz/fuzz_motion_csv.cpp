// Recorded motion (parseMotionCsv, then RecordedMotion): any text is a record
// or a MotionFileError; a record it accepts must make a spline
// (std::invalid_argument is its documented refusal) that can be sampled
// anywhere in its span without throwing.
#include "gsp/motion_csv.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    gsp::MotionRecord record = gsp::parseMotionCsv(text, "fuzz.csv");
    if (record.time.size() != record.pose.size() || record.time.size() < 2) __builtin_trap();
    const gsp::RecordedMotion motion(std::move(record), "fuzz.csv");
    const double start = motion.startTime(), end = motion.endTime();
    gsp::MotionSample s;
    for (double f : {0.0, 0.25, 0.5, 0.999})
      motion.sample(std::clamp(start + f * (end - start), start, end), s);
    motion.sample(end, s);
  } catch (const gsp::MotionFileError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
