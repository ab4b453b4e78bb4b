// Files that fingergait writes: atomically, and in formats others read.
#pragma once

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fingergait {

// A file name short enough to carry a temporary suffix beside it (a name may have 255
// bytes): `name` itself, or its first 200 bytes where it is longer.
std::string temporary_stem(const std::string& name);

// Whether a file written through a temporary renamed over `path` replaces nothing but a
// file: `path` does not exist, or it is (or links to) a regular file. A directory, a
// device (/dev/null), a FIFO or a socket would be replaced by a plain file, so the writers
// below refuse them.
bool replaceable_by_file(const std::filesystem::path& path);

// Writes `bytes` to `path` through a temporary file in the same directory that is renamed
// over `path` when complete, so a reader never sees a half-written file. Throws
// InputError naming the path when its directory cannot be written (missing, not a
// directory, no permission, read-only) or `path` is not replaceable_by_file, EnvironmentError
// (error.h) naming the path and the cause when the medium fails: a write, flush or close that
// fails, or an open or rename failing with an errno of is_environment_errno.
void write_file_atomic(const std::filesystem::path& path, std::span<const char> bytes);
void write_file_atomic(const std::filesystem::path& path, const std::string& text);
// The same for a file made of several parts, written one after the other.
void write_file_atomic(const std::filesystem::path& path,
                       std::initializer_list<std::span<const char>> parts);

// Whether `err`, the errno of a failed file operation, is the environment's rather than the
// path's: the medium full (ENOSPC, EDQUOT), a file size limit (EFBIG), an I/O error (EIO),
// the process or system out of file descriptors or memory (EMFILE, ENFILE, ENOMEM,
// ENOBUFS). Every other errno (ENOENT, ENOTDIR, EACCES, EROFS, EISDIR, ...) is the path's.
bool is_environment_errno(int err);

// The header of a NumPy .npy file (format 1.0) holding a C-order uint8 array of the given
// shape: magic, version, header length, the dict, padded so the data starts at a multiple
// of 64 bytes. The data follows it unchanged.
std::string npy_header_uint8(std::span<const std::size_t> shape);
// Header and data together.
std::string npy_uint8(std::span<const std::size_t> shape, std::span<const std::uint8_t> data);

// Files that fingergait reads: the whole of `path` into `text`, but never more than
// max_bytes + 1 bytes, so that /dev/zero and the like end (the caller refuses a text
// longer than max_bytes). The callers word their own messages from the status.
enum class ReadStatus { ok, is_directory, cannot_open, read_error };
ReadStatus read_bounded(const std::filesystem::path& path, std::size_t max_bytes,
                        std::string& text);

// The shortest decimal string that reads back as the same double (std::to_chars).
std::string format_double(double x);
// x to `digits` significant digits (printf's %g), for messages: "0.004", "58.03", "1e-05".
std::string format_significant(double x, int digits);

// `text` with every control byte (below 0x20, and 0x7f) written as \xNN, two lower-case hex
// digits, so that input quoted in a message keeps the message on one line; with
// `backslash_quotes`, '"' and '\' are written as \" and \\ too (a double-quoted YAML
// scalar's body). Other bytes, UTF-8 included, are kept.
std::string escape_control(std::string_view text, bool backslash_quotes = false);

}  // namespace fingergait
