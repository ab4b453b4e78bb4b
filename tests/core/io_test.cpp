// Tests core/src/io.cpp: the .npy image, shortest round-trip numbers, the control-character
// escaper, atomic writes, and which of their failures are the environment's.
#include "fingergait/core/io.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fingergait/core/error.h"
#include "support/file_size_limit.h"

namespace fingergait {
namespace {

TEST(Io, NpyHeaderIsNumpyFormat10) {
  const std::size_t shape[] = {3, 5};
  std::vector<std::uint8_t> data(15);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<std::uint8_t>(i);
  const std::string npy = npy_uint8(shape, data);
  ASSERT_EQ(npy.substr(0, 6), "\x93NUMPY");
  EXPECT_EQ(npy[6], 1);
  EXPECT_EQ(npy[7], 0);
  const std::size_t header_len = static_cast<unsigned char>(npy[8]) |
                                 static_cast<std::size_t>(static_cast<unsigned char>(npy[9])) << 8;
  EXPECT_EQ((10 + header_len) % 64, 0u);
  const std::string header = npy.substr(10, header_len);
  EXPECT_NE(header.find("'descr': '|u1'"), std::string::npos);
  EXPECT_NE(header.find("'fortran_order': False"), std::string::npos);
  EXPECT_NE(header.find("'shape': (3, 5)"), std::string::npos);
  EXPECT_EQ(header.back(), '\n');
  EXPECT_EQ(npy.size(), 10 + header_len + 15);
  EXPECT_EQ(static_cast<unsigned char>(npy.back()), 14);
}

TEST(Io, FormatDoubleRoundTrips) {
  for (const double x : {0.1, 1.0 / 3.0, 2.5, -1e-300, 6.283185307179586, 1e22}) {
    const std::string s = format_double(x);
    double y = 0;
    std::from_chars(s.data(), s.data() + s.size(), y);
    EXPECT_EQ(x, y) << s;
  }
  EXPECT_EQ(format_double(2.5), "2.5");
  EXPECT_EQ(format_double(4.0), "4");
}

TEST(Io, EscapeControlWritesControlBytesAsHex) {
  EXPECT_EQ(escape_control("bad\nkey\t\x7f"), "bad\\x0akey\\x09\\x7f");
  EXPECT_EQ(escape_control("μ = \"0.3\" \\"), "μ = \"0.3\" \\");  // UTF-8, quotes kept
  EXPECT_EQ(escape_control("a\"b\\c\rd", true), "a\\\"b\\\\c\\x0dd");
  EXPECT_EQ(escape_control(std::string_view("\0x", 2)), "\\x00x");
}

TEST(Io, AtomicWriteReplacesAndFailsCleanly) {
  const auto dir = std::filesystem::temp_directory_path() / "fingergait_io_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  write_file_atomic(dir / "a.txt", std::string("first"));
  write_file_atomic(dir / "a.txt", std::string("second"));
  std::ifstream in(dir / "a.txt");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), "second");
  EXPECT_THROW(write_file_atomic(dir / "missing" / "b.txt", std::string("x")), InputError);
  // A name of 250 bytes, which a file system allows: its temporary must fit too.
  const std::string long_name(250, 'n');
  write_file_atomic(dir / long_name, std::string("long"));
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / long_name));
  EXPECT_EQ(temporary_stem(long_name), std::string(200, 'n'));
  EXPECT_EQ(temporary_stem("a.txt"), "a.txt");
  // Nothing but a file is replaced: not a directory, not a FIFO.
  std::filesystem::create_directories(dir / "d");
  EXPECT_THROW(write_file_atomic(dir / "d", std::string("x")), InputError);
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  EXPECT_THROW(write_file_atomic(dir / "fifo", std::string("x")), InputError);
  EXPECT_TRUE(std::filesystem::is_fifo(dir / "fifo"));
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 4) << "no temporary left behind";
  std::filesystem::remove_all(dir);
}

TEST(Io, EnvironmentErrnosAreTheMediumsNotThePaths) {
  for (const int err : {ENOSPC, EDQUOT, EFBIG, EIO, EMFILE, ENFILE, ENOMEM, ENOBUFS})
    EXPECT_TRUE(is_environment_errno(err)) << err;
  for (const int err : {0, ENOENT, ENOTDIR, EACCES, EPERM, EROFS, EISDIR, EEXIST, ENAMETOOLONG})
    EXPECT_FALSE(is_environment_errno(err)) << err;
}

// A medium that takes no more (a file size limit: EFBIG, as ENOSPC on a full disk) is the
// environment's failure, not bad input; nothing is left behind and the old file is kept.
TEST(Io, AtomicWriteOnAFullMediumIsAnEnvironmentError) {
  const auto dir = std::filesystem::temp_directory_path() / "fingergait_io_full_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  write_file_atomic(dir / "a.txt", std::string("old"));
  {
    const test_support::FileSizeLimit limit(1024);
    try {
      write_file_atomic(dir / "a.txt", std::string(64 * 1024, 'x'));
      ADD_FAILURE() << "no exception";
    } catch (const EnvironmentError& e) {
      EXPECT_EQ(std::string(e.what()),
                "cannot write '" + (dir / "a.txt").string() + "': File too large");
    }
  }
  std::ifstream in(dir / "a.txt");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), "old");
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1) << "no temporary left behind";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fingergait
