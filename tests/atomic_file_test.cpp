// The output primitives: a file replaced only whole (atomic_file.h), text
// quoted so gnuplot evaluates none of it (run_plots.h), programs run with
// an argument vector and no shell (external_program.h), input text made
// safe for a terminal (printable_text.h).
#include "atomic_file.h"
#include "external_program.h"
#include "gsp/printable_text.h"
#include "run_plots.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace gsp::app {
namespace {

namespace fs = std::filesystem;

std::string scratch(const std::string& name) {
  std::string dir = ::testing::TempDir() + "gsp_atomic_file/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

size_t entries(const std::string& dir) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(AtomicFile, TheTargetChangesOnlyOnCommit) {
  const std::string dir = scratch("commit"), path = dir + "/f.txt";
  std::ofstream(path) << "old\n";
  AtomicFile f(path);
  f.write("new ");
  f.write(std::string(200000, 'x'));  // past the buffer: some of it is on disk already
  EXPECT_EQ(read(path), "old\n");
  f.commit();
  EXPECT_EQ(read(path), "new " + std::string(200000, 'x'));
  EXPECT_EQ(entries(dir), 1u);
  EXPECT_EQ(fs::status(path).permissions() & fs::perms::owner_read, fs::perms::owner_read);
}

TEST(AtomicFile, AnAbandonedFileLeavesTheTargetAndNoTemporary) {
  const std::string dir = scratch("abandoned"), path = dir + "/f.txt";
  std::ofstream(path) << "old\n";
  {
    AtomicFile f(path);
    f.write(std::string(100000, 'y'));
  }
  EXPECT_EQ(read(path), "old\n");
  EXPECT_EQ(entries(dir), 1u);
}

TEST(AtomicFile, AFullDeviceIsAnErrorNamingTheFileAndTheReason) {
  try {
    AtomicFile f("/dev/full");
    f.write("a row\n");
    f.commit();
    FAIL() << "writing /dev/full succeeded";
  } catch (const OutputFileError& e) {
    EXPECT_STREQ(e.what(), "cannot write /dev/full: No space left on device");
  }
  struct stat st;
  ASSERT_EQ(::stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(AtomicFile, AMissingDirectoryIsAnErrorNamingTheFile) {
  const std::string path = scratch("missing") + "/no/such/dir/f.txt";
  try {
    AtomicFile f(path);
    FAIL() << "created " << path;
  } catch (const OutputFileError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write " + path + ": No such file or directory");
  }
}

TEST(AtomicFile, ASymbolicLinkStaysALinkToTheNewContent) {
  const std::string dir = scratch("link");
  std::ofstream(dir + "/real.txt") << "old\n";
  fs::create_symlink("real.txt", dir + "/link.txt");
  writeFileAtomically(dir + "/link.txt", "new\n");
  EXPECT_TRUE(fs::is_symlink(dir + "/link.txt"));
  EXPECT_EQ(read(dir + "/real.txt"), "new\n");
  EXPECT_EQ(entries(dir), 2u);
}

TEST(GnuplotText, StringsAreSingleQuotedWithTheQuoteDoubledAndControlBytesVisible) {
  EXPECT_EQ(gnuplotString("it's `date` @m \"x\" \\n"), "'it''s `date` @m \"x\" \\n'");
  EXPECT_EQ(gnuplotString("a\nb\x1b"), "'a\\x0ab\\x1b'");
}

TEST(GnuplotText, FileNamePartsKeepOnlySafeBytes) {
  EXPECT_EQ(fileNamePart("M600"), "M600");
  EXPECT_EQ(fileNamePart("a/b`c\n-d.e_f"), "a_b_c_-d.e_f");
  EXPECT_EQ(fileNamePart(".."), "_..");
}

TEST(PrintableText, ControlBytesBecomeEscapes) {
  EXPECT_EQ(gsp::printable("plain text/with punctuation"), "plain text/with punctuation");
  EXPECT_EQ(gsp::printable("\x1b[31mred\r\n\x7f"), "\\x1b[31mred\\x0d\\x0a\\x7f");
  EXPECT_EQ(gsp::printable("caf\xc3\xa9\xc2\x9b"), "caf\xc3\xa9\\xc2\\x9b");  // C1 escaped, other UTF-8 kept
}

TEST(ExternalProgram, ArgumentsReachTheProgramUnexpanded) {
  const std::string dir = scratch("program");
  const ProgramOutcome o = runProgram({"printf", "%s|%s", "$(touch F)", "`touch G` *"}, dir, dir + "/log");
  ASSERT_TRUE(o.started) << o.problem;
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_EQ(read(dir + "/log"), "$(touch F)|`touch G` *");
  EXPECT_FALSE(fs::exists(dir + "/F"));
  EXPECT_FALSE(fs::exists(dir + "/G"));
}

TEST(ExternalProgram, RunsInTheGivenDirectoryAndReportsItsExitCode) {
  const std::string dir = scratch("cwd");
  const ProgramOutcome o = runProgram({"ls", "no-such-file"}, dir, dir + "/log");
  ASSERT_TRUE(o.started) << o.problem;
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(read(dir + "/log").find("no-such-file"), std::string::npos);
}

TEST(ExternalProgram, AMissingProgramIsReportedAndNotRun) {
  const std::string dir = scratch("missing_program");
  const ProgramOutcome o = runProgram({"gsp-no-such-program"}, dir, dir + "/log");
  EXPECT_FALSE(o.started);
  EXPECT_EQ(o.problem, "gsp-no-such-program: No such file or directory");
}

}  // namespace
}  // namespace gsp::app
