#include "fingergait/core/output_dir.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <system_error>
#include <vector>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"

namespace fingergait {

namespace fs = std::filesystem;

namespace {

// 'PATH' (built up in place: GCC 12's -Wrestrict misfires on "'" + string).
std::string quoted(const fs::path& p) {
  std::string s(1, '\'');
  s += p.string();
  s += '\'';
  return s;
}

}  // namespace

OutputDir::OutputDir(fs::path dir, std::string flag)
    : dir_(std::move(dir)), flag_(std::move(flag)) {
  const std::string shown = quoted(dir_);
  if (dir_.empty()) throw InputError(flag_ + ": empty directory name");
  std::error_code ec;
  const fs::file_status st = fs::status(dir_, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw InputError(flag_ + ": " + shown + " exists and is not a directory");
  if (!fs::exists(st) && fs::is_symlink(fs::symlink_status(dir_, ec)))
    throw InputError(flag_ + ": " + shown + " is a link to nothing (a dangling symbolic link)");
  // The name without a trailing separator ("out/" is "out").
  fs::path clean = dir_.lexically_normal();
  if (!clean.has_filename()) clean = clean.parent_path();
  fs::path parent = clean.parent_path();
  if (parent.empty()) parent = ".";
  const std::string name = clean.filename().string();
  for (fs::path p = parent; !p.empty() && !fs::exists(fs::symlink_status(p, ec));
       p = p.parent_path())
    made_.push_back(p);
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent)) {
    const std::string what = flag_ + ": cannot create directory " + shown + ": cannot make '" +
                             parent.string() + "'" + (ec ? ": " + ec.message() : "");
    remove_made_parents();
    if (ec && is_environment_errno(ec.value())) throw EnvironmentError(what);  // (io.h)
    throw InputError(what);
  }
  std::string leaf(".");
  leaf.append(name == "." || name == ".." ? std::string("out") : temporary_stem(name));
  leaf.append(".tmp-XXXXXX");
  const std::string pattern = (parent / leaf).string();
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (::mkdtemp(buffer.data()) == nullptr) {
    const int err = errno;
    std::string what = flag_ + ": cannot write beside " + shown + ": " + std::strerror(err);
    remove_made_parents();
    if (is_environment_errno(err)) throw EnvironmentError(what);  // disk full, ... (io.h)
    throw InputError(what);
  }
  staging_ = fs::path(buffer.data());
}

OutputDir::~OutputDir() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
  remove_made_parents();
}

void OutputDir::remove_made_parents() noexcept {
  std::error_code ignored;
  for (const fs::path& p : made_) fs::remove(p, ignored);  // only while empty
}

void OutputDir::commit() {
  const std::string shown = quoted(dir_);
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_)) {
    const std::string what =
        flag_ + ": cannot create directory " + shown + (ec ? ": " + ec.message() : "");
    if (ec && is_environment_errno(ec.value())) throw EnvironmentError(what);
    throw InputError(what);
  }
  std::vector<fs::directory_entry> entries;  // listed first: the loop renames into staging
  for (const fs::directory_entry& entry : fs::directory_iterator(staging_))
    entries.push_back(entry);
  // First every entry's place: a file cannot replace a directory nor the reverse, and
  // nothing is moved when one of them would fail so.
  for (const fs::directory_entry& entry : entries) {
    const fs::path target = dir_ / entry.path().filename();
    const fs::file_status st = fs::symlink_status(target, ec);
    if (fs::exists(st) && fs::is_directory(st) != entry.is_directory())
      throw InputError(flag_ + ": cannot replace " + quoted(target) + " with a " +
                       (entry.is_directory() ? "directory" : "file"));
  }
  for (const fs::directory_entry& entry : entries) {
    const fs::path target = dir_ / entry.path().filename();
    if (entry.is_directory() && fs::is_directory(fs::symlink_status(target))) {
      // Swap the old directory out (into staging, removed below), the new one in.
      const fs::path old = staging_ / (".old-" + entry.path().filename().string());
      fs::rename(target, old, ec);
      if (!ec) fs::rename(entry.path(), target, ec);
    } else {
      fs::rename(entry.path(), target, ec);
    }
    if (ec) {
      const std::string what = flag_ + ": cannot move '" + entry.path().filename().string() +
                               "' into " + shown + ": " + ec.message();
      if (is_environment_errno(ec.value())) throw EnvironmentError(what);
      throw InputError(what);
    }
  }
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
  committed_ = true;
}

}  // namespace fingergait
