// The replay page: one self-contained HTML file (three.js r111 and the
// page's script inline, the run's data as a JSON block) that draws the
// run's robots moving, the ship, plate 2's goal, the legs coloured by stroke
// use or force, with a time slider, play/pause, speed and plots synced to it.
// Opens offline in any current browser; the URL's #t=12.5 sets the time.
#pragma once

#include "replay_scene.h"

#include <string>

namespace gsp::replay {

// The page's text. Every name and title is escaped: a robot named
// "<script>" is shown as text.
std::string replayPage(const ReplayScene& scene);

// Whether `path` is a page replayPage wrote (its generator tag in the head):
// only such a file is replaced by a new page.
bool isReplayPage(const std::string& path);

// `text` for HTML text or an attribute (& < > " ' escaped).
std::string htmlEscaped(const std::string& text);

}  // namespace gsp::replay
