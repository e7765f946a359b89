#include "run_plots.h"

#include "atomic_file.h"
#include "external_program.h"
#include "printable_text.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>

namespace gsp::app {

namespace {

// 1-based CSV columns, matching the header run_files.cpp writes.
constexpr int kColP1 = 2, kColRef = 8, kColP2 = 14, kColErr = 20, kColLegs = 24, kColRates = 36, kColAcc = 48,
              kColU = 60;

// The script names files relative to the run directory, gnuplot's working
// directory: the user's --out never appears in it.
constexpr const char* kCsv = "time_series.csv";

// Six legs of one stage as gnuplot curves from `first` (1-based).
std::string leg_curves(int first, const char* scale = "") {
  std::string s;
  for (int i = 0; i < 6; ++i)
    s += fmt::format("{}{} using 1:(${}{}) with lines title 'leg {}'", i ? ", " : "", i ? "''" : gnuplotString(kCsv),
                     first + i, scale, i + 1);
  return s;
}

std::string pose_curves(int first, bool angles, int reference = 0) {
  const char* const names[6] = {"x", "y", "z", "alpha", "beta", "gamma"};
  std::string s;
  for (int i = 0; i < 3; ++i) {
    const int c = first + (angles ? 3 : 0) + i;
    const char* scale = angles ? "*180/pi" : "";
    s += fmt::format("{}{} using 1:(${}{}) with lines lw 1.5 title '{}'", i ? ", " : "", i ? "''" : gnuplotString(kCsv),
                     c, scale, names[(angles ? 3 : 0) + i]);
    if (reference)
      s += fmt::format(", '' using 1:(${}{}) with lines dt 2 title '{} ref'", reference + (angles ? 3 : 0) + i, scale,
                       names[(angles ? 3 : 0) + i]);
  }
  return s;
}

// A PNG drawn under `temporary` in the run directory, to be renamed to `name`.
struct Figure {
  std::string name, temporary;
};

void remove_all(const std::string& directory, const std::vector<Figure>& figures) {
  for (const Figure& f : figures)
    std::remove((std::filesystem::path(directory) / f.temporary).c_str());
}

}  // namespace

std::string gnuplotString(std::string_view text) {
  std::string q = "'";
  for (const char c : printable(text))
    q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string fileNamePart(std::string_view name) {
  std::string s;
  for (const char c : name) {
    const bool keep =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '_';
    s += keep ? c : '_';
  }
  // "." and ".." are directories, not names.
  if (s.find_first_not_of('.') == std::string::npos) s = "_" + s;
  return s;
}

std::vector<std::string> plotRun(const std::string& directory, const std::string& title, const std::string& lower_name,
                                 const std::string& upper_name, std::string& problem) {
  namespace fs = std::filesystem;
  std::vector<Figure> figures;
  std::string gp =
      "set datafile separator ','\nset terminal pngcairo size 1200,800 font ',10'\nset grid\n"
      "set key outside right\nset xlabel 't (s)'\n";
  const auto figure = [&](const std::string& name, const std::string& body) {
    const Figure f{name + ".png", "." + name + ".png.part"};
    gp += fmt::format("set output {}\n{}unset multiplot\n", gnuplotString(f.temporary), body);
    figures.push_back(f);
  };
  const struct {
    std::string name;
    int stage, plate_col, ref_col;
  } stages[2] = {{lower_name, 1, kColP1, kColRef}, {upper_name, 2, kColP2, 0}};
  for (const auto& st : stages) {
    const std::string prefix = fmt::format("stage{}_{}", st.stage, fileNamePart(st.name));
    const std::string plate = st.stage == 1 ? "plate 1 (world)" : "plate 2 (world)";
    figure(prefix + "_plate",
           fmt::format("set multiplot layout 2,1 title {}\nset ylabel 'position (m)'\nplot {}\n"
                       "set ylabel 'angle (deg)'\nplot {}\n",
                       gnuplotString(title + ": " + st.name + " " + plate),
                       pose_curves(st.plate_col, false, st.ref_col), pose_curves(st.plate_col, true, st.ref_col)));
    const int err = kColErr + 2 * (st.stage - 1);
    figure(prefix + "_errors",
           fmt::format("set multiplot layout 2,1 title {}\nset ylabel 'position error (cm)'\n"
                       "plot {} using 1:(${}*100) with lines title '|e_p|'\n"
                       "set ylabel 'orientation error (deg)'\nplot '' using 1:(${}*180/pi) with lines title "
                       "'angle of R_d^T R'\n",
                       gnuplotString(title + ": " + st.name + " errors"), gnuplotString(kCsv), err, err + 1));
    const int offset = 6 * (st.stage - 1);
    figure(prefix + "_legs",
           fmt::format("set multiplot layout 2,2 title {}\nset ylabel 'length (m)'\nplot {}\n"
                       "set ylabel 'velocity (m/s)'\nplot {}\nset ylabel 'acceleration (m/s^2)'\nplot {}\n"
                       "set ylabel 'force (N)'\nplot {}\n",
                       gnuplotString(title + ": " + st.name + " legs"), leg_curves(kColLegs + offset),
                       leg_curves(kColRates + offset), leg_curves(kColAcc + offset), leg_curves(kColU + offset)));
  }
  writeFileAtomically((fs::path(directory) / "plots.gp").string(), gp);

  const ProgramOutcome run =
      runProgram({"gnuplot", "plots.gp"}, directory, (fs::path(directory) / "plots.log").string());
  if (!run.started || run.exit_code != 0) {
    remove_all(directory, figures);
    problem = run.started
                  ? fmt::format("gnuplot failed (exit {}; see {}); the CSV holds the data", run.exit_code,
                                printable((fs::path(directory) / "plots.log").string()))
                  : fmt::format("gnuplot could not run ({}; apt-get install gnuplot-nox); the CSV holds the data",
                                run.problem);
    return {};
  }
  std::vector<std::string> pngs;
  for (size_t i = 0; i < figures.size(); ++i) {
    const fs::path from = fs::path(directory) / figures[i].temporary, to = fs::path(directory) / figures[i].name;
    if (std::rename(from.c_str(), to.c_str()) != 0) {
      const int error = errno;
      remove_all(directory, std::vector<Figure>(figures.begin() + static_cast<long>(i), figures.end()));
      throw outputFileError(to.string(), error);
    }
    pngs.push_back(to.string());
  }
  return pngs;
}

}  // namespace gsp::app
