// gsp operability: the dual stage over a grid of sea states (Hs, Tp) and
// headings, each case workable or stopped by its first limit, and with a
// wave scatter diagram the share of time it works at each heading.
#pragma once

namespace CLI {
class App;
}

namespace gsp::app {

void addOperabilityCommand(CLI::App& app);

}  // namespace gsp::app
