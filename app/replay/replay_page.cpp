#include "replay_page.h"

#include "replay_assets.h"
#include "version.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace gsp::replay {

namespace {

using Json = nlohmann::ordered_json;

Json vector_json(const Eigen::Vector3d& v) { return Json::array({v[0], v[1], v[2]}); }

Json stage_json(const ReplayStage& s) {
  Json base = Json::array(), plate = Json::array();
  for (int i = 0; i < kLegs; ++i) {
    base.push_back(vector_json(s.base_joints[i]));
    plate.push_back(vector_json(s.plate_joints[i]));
  }
  return {{"name", s.name},       {"base", base},
          {"plate", plate},       {"leg_min", s.leg_min},
          {"leg_max", s.leg_max}, {"force_limit", std::isfinite(s.force_limit) ? Json(s.force_limit) : Json(nullptr)}};
}

// The samples as columns of numbers. Poses in the shortest text that reads
// back as the same double (the page's joints are those of these poses
// exactly); forces and errors, which are only coloured and plotted, to 5
// and 4 significant digits.
std::string samples_json(const ReplayScene& s) {
  std::string out;
  auto it = std::back_inserter(out);
  const auto column = [&](const char* name, auto&& write) {
    fmt::format_to(it, "\"{}\":[", name);
    for (size_t k = 0; k < s.samples.size(); ++k) {
      if (k) out += ',';
      write(s.samples[k]);
    }
    out += "]";
  };
  const auto pose = [&](const Vector6d& p) {
    for (int i = 0; i < 6; ++i)
      fmt::format_to(it, i ? ",{}" : "{}", p[i]);
  };
  out += "{";
  column("t", [&](const ReplaySample& r) { fmt::format_to(it, "{}", r.t); });
  out += ",";
  column("p1", [&](const ReplaySample& r) { pose(r.p1); });
  out += ",";
  column("p1_ref", [&](const ReplaySample& r) { pose(s.on_deck ? r.p1 : r.p1_ref); });
  out += ",";
  column("p2", [&](const ReplaySample& r) { pose(r.p2_world); });
  out += ",";
  column("U", [&](const ReplaySample& r) {
    for (int i = 0; i < 12; ++i)
      fmt::format_to(it, i ? ",{:.5g}" : "{:.5g}", r.U[i]);
  });
  out += ",";
  column("e2p", [&](const ReplaySample& r) { fmt::format_to(it, "{:.4g}", r.error2_position); });
  out += ",";
  column("e2a", [&](const ReplaySample& r) { fmt::format_to(it, "{:.4g}", r.error2_angle); });
  out += "}";
  return out;
}

// JSON inside <script>: no '<', '>' or '&' (only strings can hold them,
// where the \u escapes mean the same), so no "</script>" ends it early.
std::string script_safe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (const char c : json) {
    if (c == '<')
      out += "\\u003c";
    else if (c == '>')
      out += "\\u003e";
    else if (c == '&')
      out += "\\u0026";
    else
      out += c;
  }
  return out;
}

std::string data_json(const ReplayScene& s) {
  Json j;
  j["format"] = 1;
  j["gsp"] = studies::gspVersion();
  j["title"] = s.label;
  j["setting"] = s.setting;
  j["outcome"] = s.outcome;
  j["mounting"] = s.on_deck ? "deck" : "lab";
  j["stages"] = Json::array({s.on_deck ? Json(nullptr) : stage_json(s.lower), stage_json(s.upper)});
  Json R = Json::array();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      R.push_back(s.mount.R(r, c));
  j["mount"] = {{"R", R}, {"t", vector_json(s.mount.t)}};
  j["home1"] = Json::array();
  j["goal2"] = Json::array();
  for (int i = 0; i < 6; ++i) {
    j["home1"].push_back(s.home1[i]);
    j["goal2"].push_back(s.goal2[i]);
  }
  j["scale"] = Json::array({s.translation_scale, s.rotation_scale});
  j["ship"] =
      s.ship
          ? Json{{"length", s.ship->length}, {"beam", s.ship->beam}, {"depth", s.ship->depth}, {"draft", s.ship->draft}}
          : Json(nullptr);
  j["stride"] = s.stride;
  Json sea = Json::array();
  for (const ReplayWave& w : s.sea)
    sea.push_back(Json::array({w.amplitude, w.wavenumber, w.heading, w.phase, w.encounter_frequency}));
  j["sea"] = sea;
  std::string text = j.dump();
  // The samples, built as text (an hour's are 30,000 rows): the object's last member.
  text.pop_back();
  text += ",\"samples\":" + samples_json(s) + "}";
  return script_safe(text);
}

}  // namespace

bool isReplayPage(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  return head.find("<meta name=\"generator\" content=\"gsp replay\">") != std::string::npos;
}

std::string htmlEscaped(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string replayPage(const ReplayScene& scene) {
  if (scene.samples.empty()) throw std::invalid_argument("a replay needs at least one sample of the run");
  const std::string page = replayTemplateHtml();
  // Each placeholder once, in one pass: what is put in is never searched.
  const auto value = [&](const std::string& name) -> std::string {
    if (name == "TITLE") return htmlEscaped("gsp replay: " + scene.label + " (" + scene.setting + ")");
    if (name == "CSS") return replayCss();
    if (name == "VERSION") return htmlEscaped(studies::gspVersion());
    if (name == "DATA") return data_json(scene);
    if (name == "THREE") return threeJs();
    if (name == "JS") return replayScript();
    throw std::logic_error("replay_page.html: no placeholder @GSP_" + name + "@");
  };
  std::string out;
  size_t at = 0;
  for (;;) {
    const size_t start = page.find("@GSP_", at);
    if (start == std::string::npos) break;
    const size_t end = page.find('@', start + 5);
    if (end == std::string::npos) break;
    out.append(page, at, start - at);
    out += value(page.substr(start + 5, end - start - 5));
    at = end + 1;
  }
  out.append(page, at, std::string::npos);
  return out;
}

}  // namespace gsp::replay
