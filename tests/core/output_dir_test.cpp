// Tests core/src/output_dir.cpp: where the staging directory is made, that a destroyed
// OutputDir leaves the output as it was, what commit moves (a file replaces a file, a
// directory a directory as a whole, entries it did not write stay), the refusal of a file for
// a directory before anything moves, and the one-line messages.
#include "fingergait/core/output_dir.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fingergait/core/error.h"

namespace fingergait {
namespace {

namespace fs = std::filesystem;

// A fresh scratch directory per test.
fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "fingergait_output_dir_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

std::string read(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The names in `dir`, sorted.
std::vector<std::string> names(const fs::path& dir) {
  std::vector<std::string> out;
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string input_error(const fs::path& dir, const std::string& flag) {
  try {
    OutputDir out(dir, flag);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

TEST(OutputDir, StagesBesideTheOutputAndLeavesItAloneUnlessCommitted) {
  const fs::path root = scratch("stage");
  const fs::path dir = root / "a" / "b" / "out";
  {
    OutputDir out(dir, "--out");
    EXPECT_EQ(out.final_dir(), dir);
    // The parent is made, the output itself not yet; the staging directory is
    // ".out.tmp-XXXXXX" in the parent (six characters of mkdtemp's).
    EXPECT_TRUE(fs::is_directory(root / "a" / "b"));
    EXPECT_FALSE(fs::exists(dir));
    EXPECT_EQ(out.staging().parent_path(), root / "a" / "b");
    const std::string leaf = out.staging().filename().string();
    EXPECT_EQ(leaf.rfind(".out.tmp-", 0), 0u) << leaf;
    EXPECT_EQ(leaf.size(), std::string(".out.tmp-").size() + 6);
    EXPECT_TRUE(fs::is_directory(out.staging()));
    write(out.staging() / "trajectory.csv", "t\n");
  }
  // Not committed: the staging directory and what was in it are gone, no output made, and
  // the parents it made are gone too.
  EXPECT_FALSE(fs::exists(root / "a"));
  // A trailing separator or "/." names the same directory; "." itself stages as
  // "./.out.tmp-…".
  {
    OutputDir out(root / "c" / "", "--out");
    EXPECT_EQ(out.staging().parent_path(), root);
    EXPECT_EQ(out.staging().filename().string().rfind(".c.tmp-", 0), 0u);
  }
  {
    OutputDir out(root / "c" / ".", "--out");
    EXPECT_EQ(out.staging().parent_path(), root);
    EXPECT_EQ(out.staging().filename().string().rfind(".c.tmp-", 0), 0u);
  }
  {
    OutputDir out(".", "--out");
    EXPECT_EQ(out.staging().parent_path(), fs::path("."));
    EXPECT_EQ(out.staging().filename().string().rfind(".out.tmp-", 0), 0u)
        << out.staging().string();
  }
  EXPECT_EQ(names(root), std::vector<std::string>{});
}

// The parents it made for an output that was never committed (a refused input) go again;
// those that were there, or that hold something else by then, stay.
TEST(OutputDir, ParentsMadeForAnUncommittedOutputAreRemoved) {
  const fs::path root = scratch("made_parents");
  { OutputDir out(root / "a" / "b" / "out", "--out"); }
  EXPECT_FALSE(fs::exists(root / "a"));
  EXPECT_TRUE(fs::exists(root));
  {
    OutputDir out(root / "c" / "out", "--out");
    write(root / "c" / "other.txt", "someone else's");
  }
  EXPECT_EQ(read(root / "c" / "other.txt"), "someone else's");
  {
    OutputDir out(root / "d" / "out", "--out");
    write(out.staging() / "f.txt", "x");
    out.commit();
  }
  EXPECT_EQ(read(root / "d" / "out" / "f.txt"), "x");
}

TEST(OutputDir, CommitMovesEveryEntryAndKeepsTheRest) {
  const fs::path dir = scratch("commit") / "out";
  write(dir / "summary.json", "old summary");
  write(dir / "frames" / "000.png", "old frame 0");
  write(dir / "frames" / "001.png", "old frame 1");
  write(dir / "notes.txt", "the user's");
  fs::path staging;
  {
    OutputDir out(dir, "--out");
    staging = out.staging();
    write(out.staging() / "summary.json", "new summary");
    write(out.staging() / "trajectory.csv", "new trajectory");
    write(out.staging() / "frames" / "000.png", "new frame 0");
    out.commit();
    EXPECT_FALSE(fs::exists(staging));
  }
  EXPECT_EQ(names(dir),
            (std::vector<std::string>{"frames", "notes.txt", "summary.json", "trajectory.csv"}));
  EXPECT_EQ(read(dir / "summary.json"), "new summary");
  EXPECT_EQ(read(dir / "trajectory.csv"), "new trajectory");
  EXPECT_EQ(read(dir / "notes.txt"), "the user's");
  // The directory was replaced as a whole: the old frame 1 is gone.
  EXPECT_EQ(names(dir / "frames"), std::vector<std::string>{"000.png"});
  EXPECT_EQ(read(dir / "frames" / "000.png"), "new frame 0");
  // Nothing left beside the output.
  EXPECT_EQ(names(dir.parent_path()), std::vector<std::string>{"out"});
}

TEST(OutputDir, AFileForADirectoryIsRefusedBeforeAnythingMoves) {
  const fs::path dir = scratch("clash") / "out";
  write(dir / "frames", "a file where the frames go");
  write(dir / "summary.json", "old summary");
  OutputDir out(dir, "--out");
  write(out.staging() / "summary.json", "new summary");
  write(out.staging() / "frames" / "000.png", "frame");
  try {
    out.commit();
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--out: cannot replace '" + (dir / "frames").string() + "' with a directory");
  }
  EXPECT_EQ(read(dir / "summary.json"), "old summary");
  EXPECT_EQ(read(dir / "frames"), "a file where the frames go");
}

TEST(OutputDir, BadDirectoriesAreRefusedWithOneLineMessages) {
  const fs::path root = scratch("bad");
  write(root / "file", "x");
  EXPECT_EQ(input_error("", "--out"), "--out: empty directory name");
  EXPECT_EQ(input_error(root / "file", "--out"),
            "--out: '" + (root / "file").string() + "' exists and is not a directory");
  // A parent that is a file: nothing can be made under it.
  const fs::path under = root / "file" / "out";
  const std::string message = input_error(under, "--frames-dir");
  EXPECT_EQ(message.rfind("--frames-dir: cannot create directory '" + under.string() +
                              "': cannot make '" + (root / "file").string() + "'",
                          0),
            0u)
      << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  // A link to nothing: refused at once, not found out when the files are moved in.
  fs::create_symlink(root / "nowhere" / "x", root / "dangling");
  EXPECT_EQ(input_error(root / "dangling", "--out"),
            "--out: '" + (root / "dangling").string() +
                "' is a link to nothing (a dangling symbolic link)");
  EXPECT_EQ(names(root), (std::vector<std::string>{"dangling", "file"}));
}

}  // namespace
}  // namespace fingergait
