#include "fingergait/core/io.h"

#include <unistd.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <system_error>

#include "fingergait/core/error.h"

namespace fingergait {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

// "cannot write 'PATH': CAUSE".
std::string cannot_write(const std::filesystem::path& path, const std::string& cause) {
  std::string s = "cannot write '";
  s += path.string();
  s += "': ";
  s += cause;
  return s;
}

}  // namespace

bool is_environment_errno(int err) {
  switch (err) {
    case ENOSPC:
    case EDQUOT:
    case EFBIG:
    case EIO:
    case EMFILE:
    case ENFILE:
    case ENOMEM:
    case ENOBUFS:
      return true;
    default:
      return false;
  }
}

void write_file_atomic(const std::filesystem::path& path, std::span<const char> bytes) {
  write_file_atomic(path, {bytes});
}

std::string temporary_stem(const std::string& name) {
  return name.size() > 200 ? name.substr(0, 200) : name;
}

bool replaceable_by_file(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  return st.type() == std::filesystem::file_type::not_found ||
         st.type() == std::filesystem::file_type::regular;
}

void write_file_atomic(const std::filesystem::path& path,
                       std::initializer_list<std::span<const char>> parts) {
  if (!replaceable_by_file(path)) throw InputError(cannot_write(path, "not a regular file"));
  const std::filesystem::path tmp =
      path.parent_path() / (temporary_stem(path.filename().string()) + ".tmp." +
                            std::to_string(static_cast<long>(::getpid())));
  {
    errno = 0;
    std::unique_ptr<std::FILE, FileCloser> f(std::fopen(tmp.c_str(), "wb"));
    if (!f) {
      const int err = errno;
      if (is_environment_errno(err)) throw EnvironmentError(cannot_write(path, std::strerror(err)));
      throw InputError("cannot write '" + path.string() + "'");
    }
    bool ok = true;
    errno = 0;
    for (const std::span<const char> bytes : parts)
      ok = ok && std::fwrite(bytes.data(), 1, bytes.size(), f.get()) == bytes.size();
    ok = ok && std::fflush(f.get()) == 0;
    if (!ok || std::fclose(f.release()) != 0) {
      // The file was opened: what failed is the medium (ENOSPC, EFBIG, EIO, ...).
      const int err = errno;
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw EnvironmentError(cannot_write(path, err != 0 ? std::strerror(err) : "write failed"));
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    const std::error_code cause = ec;
    std::filesystem::remove(tmp, ec);
    if (const std::error_condition c = cause.default_error_condition();
        c.category() == std::generic_category() && is_environment_errno(c.value()))
      throw EnvironmentError(cannot_write(path, cause.message()));
    throw InputError(cannot_write(path, cause.message()));
  }
}

void write_file_atomic(const std::filesystem::path& path, const std::string& text) {
  write_file_atomic(path, std::span<const char>(text.data(), text.size()));
}

std::string npy_header_uint8(std::span<const std::size_t> shape) {
  std::string dict = "{'descr': '|u1', 'fortran_order': False, 'shape': (";
  for (std::size_t i = 0; i < shape.size(); ++i) {
    dict += std::to_string(shape[i]);
    if (i + 1 < shape.size() || shape.size() == 1) dict += ", ";
  }
  dict += "), }";
  const std::size_t preamble = 10;
  const std::size_t total = preamble + dict.size() + 1;
  const std::size_t padded = (total + 63) / 64 * 64;
  dict.append(padded - total, ' ');
  dict += '\n';
  const auto header_len = static_cast<std::uint16_t>(dict.size());
  std::string out = "\x93NUMPY";
  out += static_cast<char>(1);
  out += static_cast<char>(0);
  out += static_cast<char>(header_len & 0xff);
  out += static_cast<char>(header_len >> 8);
  return out + dict;
}

std::string npy_uint8(std::span<const std::size_t> shape, std::span<const std::uint8_t> data) {
  std::string out = npy_header_uint8(shape);
  out.append(reinterpret_cast<const char*>(data.data()), data.size());
  return out;
}

std::string format_significant(double x, int digits) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*g", digits, x);
  return text;
}

std::string format_double(double x) {
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  return std::string(buf.data(), r.ptr);
}

ReadStatus read_bounded(const std::filesystem::path& path, std::size_t max_bytes,
                        std::string& text) {
  text.clear();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return ReadStatus::is_directory;
  std::ifstream in(path, std::ios::binary);
  if (!in) return ReadStatus::cannot_open;
  std::array<char, 65536> buffer;
  while (text.size() <= max_bytes && (in.read(buffer.data(), buffer.size()) || in.gcount() > 0))
    text.append(buffer.data(), static_cast<std::size_t>(in.gcount()));
  if (in.bad()) return ReadStatus::read_error;
  return ReadStatus::ok;
}

std::string escape_control(std::string_view text, bool backslash_quotes) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (backslash_quotes && (c == '"' || c == '\\')) {
      out += '\\';
      out += c;
    } else if (byte < 0x20 || byte == 0x7f) {
      constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[byte >> 4];
      out += kHex[byte & 0xf];
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace fingergait
