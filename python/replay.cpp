// gsp.replay: the replay page of a gsp.simulate run, the page gsp simulate
// writes into the run's folder (app/replay/replay_page.h), from the arrays
// of the result. gsp.simulate keeps each run's scene (robots, goal, sea,
// scales) in the result under "_replay"; the arrays give the samples.
#include "arrays.h"
#include "bindings.h"

#include "replay_page.h"
#include "replay_scene.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace gsp::python {

namespace {

using replay::ReplayScene;

// (N,) or (N, width) of the series, N rows checked.
DoubleArray series_column(const py::dict& series, const char* name, py::ssize_t rows, py::ssize_t width) {
  if (!series.contains(name)) throw py::value_error(std::string("replay(): the run's series has no ") + name);
  DoubleArray a = py::cast<DoubleArray>(series[name]);
  const bool shape_ok =
      width == 1 ? a.ndim() == 1 && a.shape(0) == rows : a.ndim() == 2 && a.shape(0) == rows && a.shape(1) == width;
  if (!shape_ok)
    throw py::value_error(std::string("replay(): series[\"") + name + "\"] is not of the time's " +
                          std::to_string(rows) + " rows");
  return a;
}

py::dict pick_run(const py::dict& result, const py::object& run) {
  if (!result.contains("runs")) throw py::value_error("replay(): not a result of gsp.simulate (no \"runs\")");
  const py::dict runs = result["runs"].cast<py::dict>();
  if (runs.empty()) throw py::value_error("replay(): the result holds no run");
  std::string key;
  if (!run.is_none()) {
    key = run.cast<std::string>();
  } else if (runs.contains("computed-torque")) {
    key = "computed-torque";
  } else {
    key = runs.begin()->first.cast<std::string>();
  }
  if (!runs.contains(key.c_str())) {
    std::string names;
    for (const auto& item : runs)
      names += (names.empty() ? "" : ", ") + item.first.cast<std::string>();
    throw py::value_error("replay(): run: the result has no run \"" + key + "\" (it has " + names + ")");
  }
  return runs[key.c_str()].cast<py::dict>();
}

std::string write_replay(const py::dict& result, const std::string& path, const py::object& run_key) {
  const py::dict run = pick_run(result, run_key);
  if (!run.contains("_replay") || !run.contains("series"))
    throw py::value_error("replay(): the run has no \"_replay\" scene or \"series\": not a result of gsp.simulate");
  ReplayScene scene = run["_replay"].cast<ReplayScene>();
  const py::dict series = run["series"].cast<py::dict>();
  const DoubleArray t = py::cast<DoubleArray>(series["t"]);
  const py::ssize_t n = t.ndim() == 1 ? t.shape(0) : 0;
  if (n == 0) throw py::value_error("replay(): the run's series has no rows");
  const DoubleArray p1 = series_column(series, "p1", n, 6), p1_ref = series_column(series, "p1_ref", n, 6),
                    p2 = series_column(series, "p2_world", n, 6), U = series_column(series, "U", n, 12),
                    e2p = series_column(series, "error2_position", n, 1),
                    e2a = series_column(series, "error2_angle", n, 1);
  // The rows a run folder's page keeps (every stride-th and the last), as its CSV writes them.
  for (py::ssize_t k = 0; k < n; ++k) {
    if (k % scene.stride != 0 && k != n - 1) continue;
    replay::ReplaySample s;
    s.t = t.at(k);
    for (int i = 0; i < 6; ++i) {
      s.p1[i] = p1.at(k, i);
      s.p1_ref[i] = p1_ref.at(k, i);
      s.p2_world[i] = p2.at(k, i);
    }
    for (int i = 0; i < 12; ++i)
      s.U[i] = U.at(k, i);
    s.error2_position = e2p.at(k);
    s.error2_angle = e2a.at(k);
    scene.samples.push_back(replay::asWritten(s));
  }
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(fs::symlink_status(path, ec)) &&
      !(fs::is_regular_file(fs::symlink_status(path, ec)) && replay::isReplayPage(path)))
    throw py::value_error("replay(): " + path + ": exists and is not a replay page gsp wrote: not replaced");
  const std::string page = replay::replayPage(scene);
  // Whole or not at all: a temporary beside it, renamed.
  const std::string temporary = path + ".gsp-tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(page.data(), static_cast<std::streamsize>(page.size()));
    if (!out.flush()) {
      out.close();
      fs::remove(temporary, ec);
      throw std::runtime_error("replay(): cannot write " + temporary);
    }
  }
  fs::rename(temporary, path, ec);
  if (ec) {
    fs::remove(temporary);
    throw std::runtime_error("replay(): cannot write " + path + ": " + ec.message());
  }
  return path;
}

}  // namespace

void bindReplay(py::module_& m) {
  const py::class_<ReplayScene> scene_type(m, "_ReplayScene",
                                           "A run's robots, goal, sea and scales for gsp.replay (opaque).");
  m.def("replay", &write_replay, py::arg("result"), py::arg("path"), py::arg("run") = py::none(),
        R"(Writes the replay page of a gsp.simulate run: the page `gsp simulate` writes into its run folder
(replay.html), one HTML file with three.js inline that opens offline in a browser and shows the run's
robots moving, the ship, plate 2's goal, the legs coloured by stroke use or force, a time slider and plots.

    >>> r = gsp.simulate(duration=10, runs=["computed-torque"])
    >>> gsp.replay(r, "replay.html")

  result  what gsp.simulate returned
  path    the page to write; a file there that is not a page gsp wrote is not replaced (ValueError)
  run     the run's key ("computed-torque", "paper", "paper-decoupled"); default: computed-torque, or the
          only run
Returns the path. The samples are those the CLI's page keeps (50 a second, at most 30,000), rounded as
its time_series.csv writes them, so the page is the CLI's for the same options.)");
}

}  // namespace gsp::python
