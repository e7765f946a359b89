// The gsp command on bad input, run as a user would run it, for what
// simulate_cli_test (gsp simulate's runs) and the readers' own tests do not
// cover: flags, files that are missing or malformed, and the two inputs
// that used to end the process with abort() (exit 134): a JSON number
// beyond double's range, and a robot whose legs cannot reach mid-stroke.
// Each must give exit code 2 (bad input) or 3 (outside the workspace) and a
// message naming the flag, key or file; flag errors too, which CLI11 would
// number 105 to 109 (app/main.cpp maps them to the documented 2).
#include <gsp_kernels.h>
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>

namespace {

struct Outcome {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// One directory per process: CTest runs each case as its own process, in parallel.
std::string scratch() {
  std::string dir = ::testing::TempDir() + "gsp_bad_input_cli/" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  return dir;
}

std::string write_file(const std::string& file, const std::string& text) {
  std::string path = scratch() + "/" + file;
  std::ofstream(path) << text;
  return path;
}

// `stdin_text` is written to a file and redirected, so no shell quoting is involved.
Outcome gsp(const std::string& args, const std::string& stdin_text = "") {
  const std::string in = write_file("stdin.txt", stdin_text);
  const std::string command = std::string(GSP_EXE) + " " + args + " < " + in + " 2>&1";
  Outcome o;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return o;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0)
    o.output.append(buf.data(), n);
  const int status = pclose(pipe);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return o;
}

std::string shipped(const std::string& robot) {
  std::ifstream in(std::string(GSP_SOURCE_DIR) + "/robots/" + robot + ".toml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  return s.replace(s.find(from), from.size(), to);
}

TEST(Version, NamesTheReleaseAndTheKernelsGeneratorHash) {
  const Outcome o = gsp("--version");
  EXPECT_EQ(o.exit_code, 0) << o.output;
  EXPECT_EQ(o.output.rfind("gsp " GSP_VERSION "\n", 0), 0u) << o.output;
  EXPECT_NE(o.output.find(gsp::gen::kGeneratorInputsHash), std::string::npos) << o.output;
}

struct Case {
  const char* what;
  std::string args, stdin_text;
  int exit_code;
  std::string message;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.what; }

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, GivesItsExitCodeAndNamesTheProblem) {
  const Case& c = GetParam();
  const Outcome o = gsp(c.args, c.stdin_text);
  EXPECT_EQ(o.exit_code, c.exit_code) << o.output;
  EXPECT_NE(o.output.find(c.message), std::string::npos) << "missing: " << c.message << "\n" << o.output;
}

const std::string kDynamics = "dynamics";
const std::string kRequest = R"({"system":"E1500","mode":"inverse","p":[0,0,1.658135,0,0,0],"pd":[0,0,0,0,0,0],)";

std::vector<Case> cases() {
  const std::string wide =
      write_file("wide.toml", replaced(shipped("M600"), "base_radius = 0.354", "base_radius = 5.0"));
  const std::string header = write_file("header.toml", "[#]\nname = \"x\"\n");
  const std::string scenario = write_file("bad.toml", "[time]\nduration = -1\n");
  const std::string out = " --out " + scratch() + "/out --no-plots";
  return {
      {"no subcommand", "", "", 2, "a subcommand is required: simulate, ship-motion, ik, fk, dynamics"},
      {"unknown subcommand", "fly", "", 2,
       "unknown subcommand \"fly\"; the subcommands are simulate, ship-motion, ik, fk, dynamics"},
      {"unknown top-level flag", "--warp", "", 2, "--warp"},
      {"unknown flag", "simulate --warp 9" + out, "", 2, "--warp"},
      {"misspelt flag", "simulate --durration 10" + out, "", 2,
       "gsp simulate: unknown flag --durration (did you mean --duration?); gsp simulate --help lists the flags\n"},
      {"misspelt flag with its value after =", "simulate --durration=10" + out, "", 2,
       "gsp simulate: unknown flag --durration (did you mean --duration?);"},
      {"two misspelt flags, each named", "simulate --durration 10 --lwer E1500" + out, "", 2,
       "unknown flag --durration (did you mean --duration?), unknown flag --lwer (did you mean --lower"},
      {"a word that is no flag", "simulate stray" + out, "", 2,
       "gsp simulate: unexpected argument \"stray\"; gsp simulate --help lists the flags"},
      {"misspelt flag before the subcommand", "--durration 10 simulate" + out, "", 2,
       "gsp: unknown flag --durration; gsp --help lists the flags and the subcommands"},
      {"subcommand's flag before the subcommand", "--duration 10 simulate" + out, "", 2,
       "gsp: unknown flag --duration (a flag of gsp simulate: give it after simulate)"},
      {"text for a number", "simulate --duration soon" + out, "", 2, "--duration"},
      {"flag without its value", "simulate" + out + " --duration", "", 2, "--duration"},
      {"ship-motion: zero step", "ship-motion --duration 1 --step 0", "", 2, "--step"},
      {"negative duration", "simulate --duration -1" + out, "", 2, "--duration"},
      {"missing robot file", "simulate --lower /nonexistent/r.toml" + out, "", 2, "/nonexistent/r.toml"},
      {"robot whose legs cannot reach mid-stroke", "simulate --upper " + wide + out, "", 2,
       "no level pose puts the legs at mid-stroke"},
      {"missing scenario file", "simulate --scenario /nonexistent/s.toml" + out, "", 2, "/nonexistent/s.toml"},
      {"bad scenario value", "simulate --scenario " + scenario + out, "", 2, "bad.toml:2:"},
      {"table header with a bad key (toml++ issue 294)", "simulate --lower " + header + out, "", 2, "header.toml:1:"},
      {"missing motion file", "simulate --motion /nonexistent/m.csv" + out, "", 2, "/nonexistent/m.csv"},
      {"dynamics: empty request", kDynamics, "", 2, "request: not valid JSON"},
      {"dynamics: not an object", kDynamics, "[1, 2]", 2, "request: expected a JSON object"},
      {"dynamics: truncated", kDynamics, kRequest, 2, "request: not valid JSON"},
      {"dynamics: number beyond double", kDynamics, kRequest + R"("pdd":[0,0,0,0,0,1e400]})", 2,
       "request: a number is out of range"},
      {"dynamics: NaN literal", kDynamics, kRequest + R"("pdd":[0,0,0,0,0,NaN]})", 2, "request: not valid JSON"},
      {"dynamics: string in a vector", kDynamics, kRequest + R"("pdd":[0,0,0,0,0,"1"]})", 2,
       "\"pdd\"[5] is not a number"},
      {"dynamics: robot file whose legs cannot reach mid-stroke", kDynamics,
       R"({"system":")" + wide + R"(","mode":"inverse","p":[0,0,0.6,0,0,0],"pd":[0,0,0,0,0,0],"pdd":[0,0,0,0,0,0]})", 2,
       "no level pose puts the legs at mid-stroke"},
      {"dynamics: outside the workspace", kDynamics,
       R"({"system":"E1500","mode":"inverse","p":[0,0,3,0,0,0],"pd":[0,0,0,0,0,0],"pdd":[0,0,0,0,0,0]})", 3,
       "above its stroke"},
  };
}

INSTANTIATE_TEST_SUITE_P(Cases, BadInput, ::testing::ValuesIn(cases()), [](const auto& info) {
  std::string n = info.param.what;
  for (char& c : n)
    c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return n;
});

}  // namespace
