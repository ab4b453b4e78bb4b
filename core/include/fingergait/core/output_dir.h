// Staged output (the CLI's run, atlas, render and plan; the Python package's Run.write and
// render): a command writes into a fresh temporary directory beside its output
// directory and moves the finished files into place at the end, so a refused run, a
// failure while writing or a kill leaves the output directory as it was.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace fingergait {

class OutputDir {
 public:
  // Makes DIR's parent if missing and a temporary directory ".NAME.tmp-XXXXXX" in it; the
  // parent directories it made are removed again unless committed (when still empty).
  // Throws InputError naming `flag` and DIR when DIR exists and is not a directory or
  // nothing can be written there, EnvironmentError when the temporary directory cannot be
  // made for the medium's sake (disk full, ...: io.h's is_environment_errno).
  OutputDir(std::filesystem::path dir, std::string flag);
  // Removes the temporary directory and whatever is in it, and the parents it made, unless
  // committed.
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // Where the command writes (the temporary directory).
  const std::filesystem::path& staging() const { return staging_; }
  // The output directory itself.
  const std::filesystem::path& final_dir() const { return dir_; }

  // Moves every entry of the staging directory into DIR (made if missing), each with one
  // rename(2): a file replaces the file of that name; a directory (frames/) replaces the
  // directory of that name as a whole. Entries of DIR that the command did not write are
  // left alone. Throws InputError naming the entry that could not be moved.
  void commit();

 private:
  std::filesystem::path dir_;
  std::string flag_;
  std::filesystem::path staging_;
  std::vector<std::filesystem::path> made_;  // the parents made, deepest first
  bool committed_ = false;

  void remove_made_parents() noexcept;
};

}  // namespace fingergait
