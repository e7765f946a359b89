#include "progress_bar.h"

#include <fmt/format.h>

#include <unistd.h>

#include <cmath>
#include <iostream>
#include <memory>

namespace gsp::app {

std::function<void(double)> progressBar(const std::string& label) {
  const bool tty = isatty(STDERR_FILENO);
  auto last = std::make_shared<int>(-1);
  return [=](double f) {
    const int pct = static_cast<int>(std::lround(f * 100));
    if (pct == *last || (!tty && pct % 25 != 0)) return;
    *last = pct;
    if (tty) {
      const int w = 30, filled = pct * w / 100;
      std::cerr << fmt::format("\r  [{}{}] {:3d}% {}", std::string(filled, '#'), std::string(w - filled, ' '), pct,
                               label)
                << (pct == 100 ? "\n" : "") << std::flush;
    } else {
      std::cerr << fmt::format("  {:3d}% {}\n", pct, label);
    }
  };
}

}  // namespace gsp::app
