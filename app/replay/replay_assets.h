// The replay page's files, embedded at build time (embed_assets.cmake):
// its HTML template, its style, its script, and three.js r111 from Debian's
// libjs-three (MIT licence), so that gsp writes a page that needs no network
// and reads nothing at run time.
#pragma once

#include <string>

namespace gsp::replay {

std::string replayTemplateHtml();  // replay_page.html, with @GSP_...@ placeholders
std::string replayCss();           // replay.css
std::string replayScript();        // replay.js
std::string threeJs();             // /usr/share/javascript/three/three.min.js

}  // namespace gsp::replay
