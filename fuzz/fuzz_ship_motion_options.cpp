// The sea and the ship (gsp::ShipMotion, what `gsp ship-motion` and
// `gsp simulate` build from their flags): fifteen numbers and three
// integers taken from the input's bytes. Every choice is either refused
// (InvalidShipOption naming the option) or gives a motion whose samples are
// all finite: no NaN may reach a CSV or the reference.
#include "gsp/ship_motion.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace {

// Reads the next value from the input, zero once it is used up.
struct Bytes {
  const std::uint8_t* data;
  std::size_t size;
  template <class T>
  T next() {
    T v{};
    if (size >= sizeof v) {
      std::memcpy(&v, data, sizeof v);
      data += sizeof v;
      size -= sizeof v;
    }
    return v;
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in{data, size};
  gsp::ShipMotionOptions o;
  o.sea_state = in.next<std::uint8_t>() % 10;  // 9 is out of range
  if (in.next<std::uint8_t>() & 1) o.significant_height = in.next<double>();
  if (in.next<std::uint8_t>() & 1) o.peak_period = in.next<double>();
  o.heading = in.next<double>();
  o.crests = in.next<std::uint8_t>() & 1 ? gsp::Crests::short_crested : gsp::Crests::long_crested;
  o.spreading_exponent = in.next<double>();
  o.components = 1 + in.next<std::uint8_t>();  // small: the sampling is the point, not the count
  o.seed = in.next<std::uint64_t>();
  gsp::ShipParticulars& s = o.ship;
  for (double* v :
       {&s.length, &s.beam, &s.depth, &s.draft, &s.block_coefficient, &s.speed, &s.roll_period, &s.roll_damping_ratio})
    if (in.next<std::uint8_t>() & 1) *v = in.next<double>();
  try {
    const gsp::ShipMotion motion(o);
    gsp::MotionSample sample;
    for (double t : {0.0, 1.0, 37.5, 3600.0, 86400.0}) {
      motion.sample(t, sample);
      if (!sample.pose.allFinite() || !sample.rate.allFinite() || !sample.accel.allFinite()) std::abort();
    }
  } catch (const gsp::InvalidShipOption&) {
  }
  return 0;
}
