// Files that fingergait writes: atomically, and in formats others read.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace fingergait {

// Writes `bytes` to `path` through a temporary file in the same directory that is renamed
// over `path` when complete, so a reader never sees a half-written file. Throws
// InputError naming the path when it cannot be written.
void write_file_atomic(const std::filesystem::path& path, std::span<const char> bytes);
void write_file_atomic(const std::filesystem::path& path, const std::string& text);

// A NumPy .npy (format 1.0) image of a C-order uint8 array of the given shape.
std::string npy_uint8(std::span<const std::size_t> shape, std::span<const std::uint8_t> data);

// The shortest decimal string that reads back as the same double (std::to_chars).
std::string format_double(double x);

}  // namespace fingergait
