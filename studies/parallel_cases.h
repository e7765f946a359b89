// Independent cases on several threads: the operability sweep's and the
// sensitivity's.
#pragma once

#include <cstddef>
#include <functional>

namespace gsp::studies {

// Runs body(k) once for each k in [0, count) on `jobs` threads, this one
// among them, handing the cases out in order. The first exception stops the
// handing out and is rethrown here once every thread has ended.
void forEachInParallel(std::size_t count, int jobs, const std::function<void(std::size_t)>& body);

}  // namespace gsp::studies
