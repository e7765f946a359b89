// Vessel RAO tables (parseWamit4, parseRaoCsv): any text is a table or a
// VesselFileError; a table it accepts is in order and finite, and answers
// vesselResponse at any frequency and heading with finite responses or a
// stated range. The first byte picks the format ('4': WAMIT, else CSV).
#include "gsp/vessel_rao.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool wamit = data[0] == '4';
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    gsp::RaoTableDescription d;
    d.port_starboard_symmetric = size % 2 == 0;
    d.short_waves = gsp::ShortWaves::zero;
    const gsp::VesselRaos v = wamit ? gsp::parseWamit4(text, "fuzz.4", 1.0, d) : gsp::parseRaoCsv(text, "fuzz.csv");
    if (v.frequencies.empty() || v.headings.empty() || v.raos.size() != v.frequencies.size() * v.headings.size())
      __builtin_trap();
    for (std::size_t f = 1; f < v.frequencies.size(); ++f)
      if (!(v.frequencies[f] > v.frequencies[f - 1])) __builtin_trap();
    for (double w : {1e-3, 0.3, 0.7, 1.2, 3.0, 50.0})
      for (double beta : {-7.0, 0.0, 1.0, 3.14159, 4.0, 6.2, 13.0}) {
        gsp::VesselRange range;
        const gsp::VesselResponse r = gsp::vesselResponse(v, w, beta, range);
        for (const auto& c : r)
          if (!std::isfinite(c.real()) || !std::isfinite(c.imag())) __builtin_trap();
      }
  } catch (const gsp::VesselFileError&) {
  }
  return 0;
}
