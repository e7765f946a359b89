// A zero-phase low-pass for recorded signals (identification's estimate of
// the plates' rates and accelerations, docs/model.md section 13): a
// fourth-order Butterworth (two biquads, bilinear with the corner
// prewarped) run forward and then backward, so the phase cancels and the
// magnitude is the Butterworth's squared: -6 dB at the corner, flat to 1e-5
// below a quarter of it. The ends are padded by odd reflection (six
// corner periods) and each pass starts in the steady state of its first
// sample, so a constant or a ramp passes unchanged.
#pragma once

#include <vector>

namespace gsp {

// `x` sampled at `rate` (Hz), filtered in place with corner `corner` (Hz,
// below rate / 2). Throws std::invalid_argument otherwise or for fewer than
// two samples.
void zeroPhaseLowPass(std::vector<double>& x, double rate, double corner);

}  // namespace gsp
