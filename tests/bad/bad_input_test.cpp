// Tests the contract for bad input across the fingergait program: every case of
// tests/bad/cases.txt, run through the real CLI, exits with 2 and prints one line on
// standard error that holds the case's fragment, prints nothing on standard output,
// leaves its scratch directory exactly as it was and ends within the time limit.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "support/subprocess.h"
#include "support/test_paths.h"

namespace fingergait {
namespace {

namespace fs = std::filesystem;

// The time a refusal may take (the slowest case simulates a short roll before it finds
// --out unwritable; sanitizer builds are several times slower).
constexpr int kTimeLimitSeconds = 60;

const fs::path kBadDir = fs::path(FINGERGAIT_SOURCE_DIR) / "tests/bad";
const fs::path kInputs = kBadDir / "inputs";

// One line of cases.txt.
struct Case {
  std::string name;
  std::string args;      // the arguments, with @IN@, @WORK@, @OUT@, @FILE@, @EMPTY@, <STDIN
  std::string fragment;  // with the same placeholders
  int line = 0;          // in cases.txt
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name << " (cases.txt line " << c.line << ")";
}

std::string trim(std::string_view s) {
  const std::size_t begin = s.find_first_not_of(" \t\r");
  if (begin == std::string_view::npos) return "";
  const std::size_t end = s.find_last_not_of(" \t\r");
  return std::string(s.substr(begin, end - begin + 1));
}

// The cases of the manifest; a malformed line becomes a case whose name says so, which
// the well-formedness test reports.
std::vector<Case> load_cases() {
  std::vector<Case> cases;
  std::ifstream in(kBadDir / "cases.txt");
  std::string text;
  for (int number = 1; std::getline(in, text); ++number) {
    const std::string line = trim(text);
    if (line.empty() || line[0] == '#') continue;
    const std::size_t bar1 = line.find('|');
    const std::size_t bar2 = bar1 == std::string::npos ? bar1 : line.find('|', bar1 + 1);
    if (bar2 == std::string::npos || line.find('|', bar2 + 1) != std::string::npos) {
      cases.push_back({"malformed_line_" + std::to_string(number), "", "", number});
      continue;
    }
    cases.push_back({trim(line.substr(0, bar1)), trim(line.substr(bar1 + 1, bar2 - bar1 - 1)),
                     trim(line.substr(bar2 + 1)), number});
  }
  return cases;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// Where a case runs: its scratch directory (what the program may see and must not
// change), the directory of the process's captured outputs, and the placeholders.
struct Workspace {
  fs::path work, io;

  explicit Workspace(const std::string& name) {
    const fs::path base =
        fs::temp_directory_path() / ("fingergait_bad_" + std::to_string(::getpid()) + "_" + name);
    work = base / "work";
    io = base / "io";
    fs::remove_all(base);
    fs::create_directories(work);
    fs::create_directories(io);
    std::ofstream(work / "regular_file") << "not a directory\n";
  }
  ~Workspace() {
    std::error_code ec;
    fs::remove_all(work.parent_path(), ec);
  }
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;

  std::string expand(std::string s) const {
    s = replace_all(s, "@IN@", kInputs.string());
    s = replace_all(s, "@WORK@", work.string());
    s = replace_all(s, "@OUT@", (work / "out").string());
    return replace_all(s, "@FILE@", (work / "regular_file").string());
  }
};

// Every file and directory under `dir` with its contents ("/" for a directory).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(entry.path(), dir).string();
    files[rel] = entry.is_directory() ? "/" : test_support::read_file(entry.path());
  }
  return files;
}

struct Outcome {
  test_support::ProcessResult process;
  double seconds = 0.0;
  bool unchanged = true;
  std::string changed;  // what changed in the scratch directory
};

// Runs one case's command line (placeholders expanded) under coreutils' timeout.
Outcome run_case(const Case& c, const Workspace& ws) {
  std::vector<std::string> args{"-k", "5", std::to_string(kTimeLimitSeconds), FINGERGAIT_EXE};
  fs::path input = "/dev/null";
  std::istringstream tokens(ws.expand(c.args));
  for (std::string t; tokens >> t;) {
    if (t.size() > 1 && t[0] == '<') {
      input = t.substr(1);
    } else if (t == "@EMPTY@") {
      args.emplace_back();
    } else {
      args.push_back(t);
    }
  }
  const auto before = snapshot(ws.work);
  const auto t0 = std::chrono::steady_clock::now();
  Outcome o;
  o.process = test_support::run_process("/usr/bin/timeout", args, ws.io, input);
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto after = snapshot(ws.work);
  for (const auto& [name, content] : after) {
    const auto it = before.find(name);
    if (it == before.end()) {
      o.changed += " left behind: " + name + ";";
    } else if (it->second != content) {
      o.changed += " changed: " + name + ";";
    }
  }
  for (const auto& [name, content] : before)
    if (!after.count(name)) o.changed += " removed: " + name + ";";
  o.unchanged = o.changed.empty();
  return o;
}

// What is wrong with an outcome under the contract; empty when it is kept.
std::vector<std::string> problems(const Outcome& o, const std::string& fragment) {
  std::vector<std::string> found;
  const auto& p = o.process;
  if (p.exit_code == 124 || p.exit_code == 128 + 9)
    found.push_back("did not end within " + std::to_string(kTimeLimitSeconds) + " s");
  if (p.exit_code != 2) found.push_back("exit code " + std::to_string(p.exit_code) + ", not 2");
  if (!p.out.empty()) found.push_back("printed on standard output: " + p.out.substr(0, 200));
  if (p.err.empty() || p.err.back() != '\n' || std::count(p.err.begin(), p.err.end(), '\n') != 1) {
    found.push_back("standard error is not exactly one line: '" + p.err.substr(0, 400) + "'");
  }
  if (p.err.rfind("fingergait: ", 0) != 0)
    found.push_back("the message does not start with 'fingergait: '");
  if (fragment.empty() || p.err.find(fragment) == std::string::npos)
    found.push_back("the message does not contain '" + fragment + "': " + p.err);
  if (!o.unchanged) found.push_back("the scratch directory changed:" + o.changed);
  if (o.seconds > kTimeLimitSeconds) found.push_back("took " + std::to_string(o.seconds) + " s");
  return found;
}

// `fingergait sweep` runs the Python package (python3 -m fingergait.sweep): its cases need
// the package, which the build gives them through FINGERGAIT_PYTHON and PYTHONPATH
// (tests/bad/CMakeLists.txt) where it builds it, and not in the sanitizer builds.
bool is_sweep(const Case& c) { return c.args.rfind("sweep ", 0) == 0; }
bool python_package_built() { return std::getenv("FINGERGAIT_PYTHON") != nullptr; }

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, IsRefusedCleanly) {
  const Case& c = GetParam();
  if (is_sweep(c) && !python_package_built())
    GTEST_SKIP() << "fingergait sweep needs the Python package, not built here";
  SCOPED_TRACE("cases.txt line " + std::to_string(c.line) + ": fingergait " + c.args);
  const Workspace ws(c.name);
  const Outcome o = run_case(c, ws);
  for (const std::string& problem : problems(o, ws.expand(c.fragment))) ADD_FAILURE() << problem;
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string name = info.param.name;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Cases, BadInput, ::testing::ValuesIn(load_cases()), case_name);

// The placeholders' files named by a case: "@IN@/x" tokens, also inside points:@IN@/x and
// <@IN@/x.
std::vector<fs::path> inputs_named(const Case& c) {
  std::vector<fs::path> files;
  for (std::size_t at = c.args.find("@IN@"); at != std::string::npos;
       at = c.args.find("@IN@", at + 1)) {
    const std::size_t end = c.args.find(' ', at);
    files.push_back(kInputs.string() + c.args.substr(at + 4, end == std::string::npos
                                                                 ? std::string::npos
                                                                 : end - at - 4));
  }
  return files;
}

TEST(BadInputManifest, IsWellFormed) {
  const std::vector<Case> cases = load_cases();
  EXPECT_GE(cases.size(), 40u);
  std::set<std::string> names;
  for (const Case& c : cases) {
    SCOPED_TRACE("cases.txt line " + std::to_string(c.line));
    EXPECT_EQ(c.name.rfind("malformed_line_", 0), std::string::npos)
        << "not 'name | arguments | fragment'";
    EXPECT_TRUE(names.insert(case_name(::testing::TestParamInfo<Case>(c, 0))).second)
        << "duplicate name " << c.name;
    EXPECT_GE(c.fragment.size(), 5u) << "a fragment that short proves little";
    // A case that names an input file in inputs/ that is not there would be refused for
    // the wrong reason ("cannot be opened") — missing files live in @WORK@.
    for (const fs::path& file : inputs_named(c)) EXPECT_TRUE(fs::exists(file)) << file;
  }
}

TEST(BadInputManifest, EveryInputFileIsUsed) {
  std::string all;
  for (const Case& c : load_cases()) all += c.args + "\n" + c.fragment + "\n";
  for (const auto& entry : fs::directory_iterator(kInputs)) {
    const std::string name = entry.path().filename().string();
    if (name == "valid.yaml") continue;  // the base, run by the test below
    // A points file used by a scenario is named in the scenario's fragment.
    EXPECT_NE(all.find("/" + name), std::string::npos) << name << " is in no case";
  }
}

TEST(BadInputManifest, TheValidBaseRuns) {
  // The bad scenarios are edits of valid.yaml: it must run, so each refusal is the
  // edit's doing.
  const Workspace ws("valid_base");
  const Case c{"valid", "run @IN@/valid.yaml --no-frames --out @OUT@", "", 0};
  const Outcome o = run_case(c, ws);
  EXPECT_EQ(o.process.exit_code, 0) << o.process.err;
  EXPECT_TRUE(fs::is_regular_file(ws.work / "out" / "trajectory.csv"));
}

TEST(BadInputManifest, TheValidSweepBaseRuns) {
  // The bad sweep files are edits of sweep_valid.yaml, which must run.
  if (!python_package_built()) GTEST_SKIP() << "the Python package is not built here";
  const Workspace ws("valid_sweep_base");
  const Case c{"valid_sweep", "sweep @IN@/sweep_valid.yaml --out @OUT@ --workers 0", "", 0};
  const Outcome o = run_case(c, ws);
  EXPECT_EQ(o.process.exit_code, 0) << o.process.err;
  EXPECT_TRUE(fs::is_regular_file(ws.work / "out" / "results.csv"));
}

TEST(BadInputManifest, TheCheckCanFail) {
  // Each check of the contract fails where it should: an accepted input, a wrong
  // fragment, output left behind.
  const Workspace ws("check_can_fail");
  const Case accepted{"accepted", "fc --object ellipse:4,2.5 --mu 0.3 --contacts 0,2,4", "", 0};
  const Outcome ok = run_case(accepted, ws);
  EXPECT_EQ(ok.process.exit_code, 0) << ok.process.err;
  EXPECT_GE(problems(ok, "force").size(), 3u) << "exit code, standard output, message";

  const Case refused{"refused", "fc --object ellipse:4,2.5 --mu 0 --contacts 0,2,4", "", 0};
  const Outcome bad = run_case(refused, ws);
  EXPECT_TRUE(problems(bad, "--mu: must be positive").empty());
  EXPECT_EQ(problems(bad, "--contacts").size(), 1u) << "the wrong fragment";

  const Case writes{"writes",
                    "atlas --object ellipse:4,2.5 --mu 0.3 --fingers 2 --res 4 --out @OUT@", "", 0};
  const Outcome wrote = run_case(writes, ws);
  EXPECT_EQ(wrote.process.exit_code, 0) << wrote.process.err;
  EXPECT_FALSE(wrote.unchanged);
  EXPECT_NE(wrote.changed.find("left behind: out"), std::string::npos) << wrote.changed;
}

}  // namespace
}  // namespace fingergait
