// Tests the fingergait program (cli/): fc and atlas formats against the core API, bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <set>
#include <span>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "fingergait/core/atlas.h"
#include "fingergait/core/curve.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/grasp_modes.h"
#include "fingergait/core/wrench.h"
#include "support/subprocess.h"
#include "support/test_paths.h"

extern char** environ;

namespace fingergait {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

using RunResult = test_support::ProcessResult;
using test_support::read_file;

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

// The shortest decimal that reads back as the same double.
std::string shortest(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string s;
  for (std::size_t i = 0; i < parts.size(); ++i) s += (i ? sep : "") + parts[i];
  return s;
}

std::string join_doubles(const std::vector<double>& v) {
  std::vector<std::string> parts;
  for (const double x : v) parts.push_back(shortest(x));
  return join(parts, ",");
}

std::size_t count_char(const std::string& s, char c) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), c));
}

// The modes of a grasp as the contract numbers them: fingers from 1, each ascending.
std::vector<std::vector<int>> api_modes(std::span<const Wrench> w) {
  std::vector<std::vector<int>> modes;
  if (!force_closure(w)) return modes;
  for (const ContactMask m : fc_grasp_id(w)) {
    std::vector<int> c = contacts_of(m);
    for (int& i : c) ++i;
    modes.push_back(c);
  }
  return modes;
}

AtlasRequest atlas_request(int fingers, int res, std::optional<double> slice_u3 = {}) {
  AtlasRequest r;
  r.fingers = fingers;
  r.res = res;
  r.slice_u3 = slice_u3;
  return r;
}

// A parsed NumPy .npy file (format 1.0, uint8, C order).
struct Npy {
  std::vector<std::size_t> shape;
  std::vector<std::uint8_t> data;
};

// Checks the layout of a .npy image and returns its shape and data.
void parse_npy(const std::string& bytes, Npy& npy) {
  ASSERT_GE(bytes.size(), 10u);
  ASSERT_EQ(bytes.substr(0, 6), std::string("\x93NUMPY"));
  ASSERT_EQ(bytes[6], 1) << "major version";
  ASSERT_EQ(bytes[7], 0) << "minor version";
  const std::size_t header_len = static_cast<unsigned char>(bytes[8]) |
                                 static_cast<std::size_t>(static_cast<unsigned char>(bytes[9]))
                                     << 8;
  const std::size_t offset = 10 + header_len;
  ASSERT_LE(offset, bytes.size());
  EXPECT_EQ(offset % 64, 0u) << "data offset " << offset;
  const std::string header = bytes.substr(10, header_len);
  ASSERT_FALSE(header.empty());
  EXPECT_EQ(header.back(), '\n');
  std::string dict;
  for (const char c : header)
    if (c != ' ' && c != '\n') dict += c;
  EXPECT_NE(dict.find("'descr':'|u1'"), std::string::npos) << header;
  EXPECT_NE(dict.find("'fortran_order':False"), std::string::npos) << header;
  ASSERT_EQ(dict.front(), '{') << header;
  ASSERT_TRUE(dict.ends_with("}")) << header;
  const std::size_t s = dict.find("'shape':(");
  ASSERT_NE(s, std::string::npos) << header;
  const std::size_t open = s + 9, close = dict.find(')', open);
  ASSERT_NE(close, std::string::npos) << header;
  std::string dims = dict.substr(open, close - open);
  npy.shape.clear();
  std::size_t cells = 1;
  for (std::size_t start = 0; start < dims.size();) {
    std::size_t comma = dims.find(',', start);
    if (comma == std::string::npos) comma = dims.size();
    std::size_t d = 0;
    const auto r = std::from_chars(dims.data() + start, dims.data() + comma, d);
    ASSERT_EQ(r.ptr, dims.data() + comma) << header;
    npy.shape.push_back(d);
    cells *= d;
    start = comma + 1;
  }
  ASSERT_EQ(bytes.size() - offset, cells) << "data size";
  npy.data.assign(bytes.begin() + static_cast<std::ptrdiff_t>(offset), bytes.end());
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("fingergait_cli_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  // Runs fingergait with `args`, standard input from `input`, and captures both outputs.
  RunResult run(const std::vector<std::string>& args, const fs::path& input = "/dev/null") {
    return test_support::run_process(FINGERGAIT_EXE, args, dir_, input);
  }

  // The contract for bad input: exit code 2, one line on standard error that contains
  // every needle, nothing on standard output, and for atlas no file in --out.
  void expect_bad_input(const std::vector<std::string>& args,
                        const std::vector<std::string>& needles,
                        const fs::path& input = "/dev/null") {
    SCOPED_TRACE("fingergait " + join(args, " "));
    const RunResult r = run(args, input);
    EXPECT_EQ(r.exit_code, 2) << "stderr: " << r.err;
    EXPECT_EQ(r.out, "");
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.back(), '\n') << r.err;
    EXPECT_EQ(count_char(r.err, '\n'), 1u) << "not one line: " << r.err;
    EXPECT_GT(r.err.size(), 1u);
    for (const std::string& needle : needles)
      EXPECT_NE(r.err.find(needle), std::string::npos)
          << "stderr does not name '" << needle << "': " << r.err;
    if (!args.empty() && args[0] == "atlas") {
      const auto it = std::find(args.begin(), args.end(), "--out");
      if (it != args.end() && it + 1 != args.end()) {
        const fs::path out = *(it + 1);
        EXPECT_FALSE(fs::exists(out / "atlas.npy") && fs::is_regular_file(out / "atlas.npy"));
        EXPECT_FALSE(fs::exists(out / "atlas.json") && fs::is_regular_file(out / "atlas.json"));
        if (fs::is_directory(out)) {
          for (const auto& entry : fs::directory_iterator(out)) {
            EXPECT_TRUE(entry.is_directory()) << "left behind: " << entry.path();
          }
        }
      }
    }
  }

  // 32 points on the ellipse (4 cos u, 2.5 sin u), counter-clockwise.
  fs::path write_ellipse_points() {
    const fs::path path = dir_ / "ellipse32.txt";
    std::string text = "# 32 points on an ellipse, counter-clockwise\n";
    for (int k = 0; k < 32; ++k) {
      const double u = kTwoPi * k / 32;
      text += shortest(4.0 * std::cos(u)) + " " + shortest(2.5 * std::sin(u)) + "\n";
    }
    write_file(path, text);
    return path;
  }

  // Checks one `fc --json` run against the core API on the same doubles.
  void check_fc_json(const std::string& spec, double mu, const std::vector<double>& q,
                     bool* force_closure_out = nullptr) {
    const std::vector<std::string> args{
        "fc", "--object", spec, "--mu", shortest(mu), "--contacts", join_doubles(q), "--json"};
    SCOPED_TRACE("fingergait " + join(args, " "));
    const RunResult r = run(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    ASSERT_FALSE(r.out.empty());
    EXPECT_EQ(r.out.back(), '\n');
    ASSERT_EQ(count_char(r.out, '\n'), 1u) << "not one line: " << r.out;

    // One object, keys in the contract's order.
    const ordered_json j = ordered_json::parse(r.out);
    ASSERT_TRUE(j.is_object()) << r.out;
    std::vector<std::string> keys;
    for (const auto& item : j.items()) keys.push_back(item.key());
    ASSERT_EQ(keys, (std::vector<std::string>{"force_closure", "modes", "epsilon"})) << r.out;
    ASSERT_TRUE(j["force_closure"].is_boolean()) << r.out;
    ASSERT_TRUE(j["modes"].is_array()) << r.out;
    ASSERT_TRUE(j["epsilon"].is_number()) << r.out;

    // Modes: 1-based, each ascending, the list sorted.
    const bool fc = j["force_closure"].get<bool>();
    const auto modes = j["modes"].get<std::vector<std::vector<int>>>();
    for (const auto& m : modes) {
      EXPECT_FALSE(m.empty());
      EXPECT_TRUE(std::is_sorted(m.begin(), m.end())) << r.out;
      EXPECT_EQ(std::adjacent_find(m.begin(), m.end()), m.end()) << r.out;
      for (const int i : m) {
        EXPECT_GE(i, 1);
        EXPECT_LE(i, static_cast<int>(q.size()));
      }
    }
    EXPECT_TRUE(std::is_sorted(modes.begin(), modes.end())) << r.out;

    // The printed epsilon reads back as the same double.
    const std::size_t at = r.out.find("\"epsilon\":");
    ASSERT_NE(at, std::string::npos);
    const std::string eps_text = r.out.substr(at + 10, r.out.find('}', at) - at - 10);
    char* end = nullptr;
    const double eps = std::strtod(eps_text.c_str(), &end);
    EXPECT_EQ(*end, '\0') << eps_text;

    // The same verdict, modes and margin as the core API.
    const std::shared_ptr<const Curve> curve = parse_object_spec(spec);
    const std::vector<Wrench> w = grasp_map(*curve, q, mu);
    const bool api_fc = force_closure(w);
    EXPECT_EQ(fc, api_fc);
    EXPECT_EQ(modes, api_modes(w));
    const double api_eps = epsilon_l1(w, curve->max_radius());
    EXPECT_EQ(eps, api_eps) << eps_text << " vs " << shortest(api_eps);
    if (fc) {
      EXPECT_FALSE(modes.empty());
      EXPECT_GT(eps, 0.0);
    } else {
      EXPECT_TRUE(modes.empty());
      EXPECT_LE(eps, 0.0);
    }
    if (force_closure_out) *force_closure_out = fc;
  }

  // Runs an atlas command that must succeed and returns its two files.
  void run_atlas(const std::vector<std::string>& args, std::string& npy, std::string& json) {
    SCOPED_TRACE("fingergait " + join(args, " "));
    const RunResult r = run(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const auto it = std::find(args.begin(), args.end(), "--out");
    ASSERT_NE(it, args.end());
    const fs::path out = *(it + 1);
    ASSERT_TRUE(fs::is_regular_file(out / "atlas.npy"));
    ASSERT_TRUE(fs::is_regular_file(out / "atlas.json"));
    npy = read_file(out / "atlas.npy");
    json = read_file(out / "atlas.json");
  }

  fs::path dir_;
};

const std::vector<std::string> kEllipse{"--object", "ellipse:4,2.5", "--mu", "0.3"};

std::vector<std::string> cat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST_F(CliTest, FcJsonExample) {
  bool fc = false;
  check_fc_json("ellipse:4,2.5", 0.3, {0.0, 2.1, 4.2}, &fc);
  EXPECT_TRUE(fc);
  check_fc_json("ellipse:4,2.5", 0.3, {0.0, 1.0}, &fc);
  EXPECT_FALSE(fc);
  // Opposite fingers on the major axis are FC-2; four fingers give several modes.
  check_fc_json("ellipse:4,2.5", 0.3, {0.0, 3.141592653589793}, &fc);
  EXPECT_TRUE(fc);
  check_fc_json("ellipse:4,2.5", 0.3,
                {0.0, 1.5707963267948966, 3.141592653589793, 4.71238898038469}, &fc);
  EXPECT_TRUE(fc);
}

TEST_F(CliTest, FcJsonMatchesCoreApiOnRandomGrasps) {
  const std::vector<std::string> specs{"ellipse:4,2.5", "circle:1.5", "superellipse:3,2,4",
                                       "points:" + write_ellipse_points().string()};
  const std::vector<double> mus{0.1, 0.3, 0.6, 1.0};
  std::mt19937_64 rng(20240607);
  std::uniform_real_distribution<double> angle(0.0, kTwoPi);
  std::uniform_int_distribution<int> fingers(2, 6);
  int fc_count = 0, not_fc_count = 0;
  for (int k = 0; k < 52; ++k) {
    const int n = fingers(rng);
    std::vector<double> q;
    while (static_cast<int>(q.size()) < n) {
      const double u = angle(rng);
      bool apart = true;
      for (const double v : q) apart = apart && std::fabs(std::remainder(u - v, kTwoPi)) > 1e-3;
      if (apart) q.push_back(u);
    }
    bool fc = false;
    check_fc_json(specs[static_cast<std::size_t>(k) % specs.size()],
                  mus[static_cast<std::size_t>(k / 4) % mus.size()], q, &fc);
    if (HasFatalFailure()) return;
    (fc ? fc_count : not_fc_count) += 1;
  }
  EXPECT_GE(fc_count, 5);
  EXPECT_GE(not_fc_count, 5);
}

std::vector<std::string> fc_args(const std::string& contacts) {
  return cat(cat({"fc"}, kEllipse), {"--contacts", contacts});
}

TEST_F(CliTest, FcInWords) {
  // A force-closure grasp with several modes: the verdict and every mode in the text.
  const std::vector<double> q{0.0, 1.5707963267948966, 3.141592653589793, 4.71238898038469};
  const std::string contacts = join_doubles(q);
  const RunResult r = run(fc_args(contacts));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto curve = make_ellipse(4, 2.5);
  const auto modes = api_modes(grasp_map(*curve, q, 0.3));
  ASSERT_GE(modes.size(), 2u);
  std::string text = r.out;
  for (std::size_t at; (at = text.find(contacts)) != std::string::npos;)
    text.erase(at, contacts.size());
  EXPECT_NE(text.find("force-closure"), std::string::npos) << r.out;
  EXPECT_EQ(text.find("not force-closure"), std::string::npos) << r.out;
  for (const auto& m : modes) {
    std::vector<std::string> parts;
    for (const int i : m) parts.push_back(std::to_string(i));
    EXPECT_NE(text.find(join(parts, ",")), std::string::npos)
        << "mode " << join(parts, ",") << " missing: " << r.out;
  }
  EXPECT_NE(r.out.front(), '{') << "words, not JSON: " << r.out;

  // Not force-closure.
  const RunResult r2 = run(fc_args("0,1"));
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_EQ(r2.err, "");
  EXPECT_NE(r2.out.find("not force-closure"), std::string::npos) << r2.out;
}

TEST_F(CliTest, FcWrenchesFromFileAndStdin) {
  const fs::path unit = dir_ / "unit.txt", half = dir_ / "half.txt";
  write_file(unit,
             "# the six unit wrenches\n"
             "1 0 0\n-1 0 0\n\n"
             "0 1 0   # +e2\n0 -1 0\n"
             "   \n"
             "0 0 1\n0 0 -1\n");
  // All in the closed half-space tau >= 0 (and more): positively spans no R^3.
  write_file(half, "1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n1 1 0.5\n");
  for (const auto& [path, expected] :
       {std::pair{unit, std::string("{\"force_closure\":true}\n")},
        std::pair{half, std::string("{\"force_closure\":false}\n")}}) {
    SCOPED_TRACE(path.string());
    const RunResult from_file = run({"fc", "--wrenches", path.string()});
    EXPECT_EQ(from_file.exit_code, 0) << from_file.err;
    EXPECT_EQ(from_file.out, expected);
    EXPECT_EQ(from_file.err, "");
    const RunResult from_stdin = run({"fc", "--wrenches", "-"}, path);
    EXPECT_EQ(from_stdin.exit_code, 0) << from_stdin.err;
    EXPECT_EQ(from_stdin.out, expected);
    EXPECT_EQ(from_stdin.err, "");
  }

  // Random sets against the core API.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_int_distribution<int> size(3, 9);
  int fc_count = 0;
  for (int k = 0; k < 12; ++k) {
    std::vector<Wrench> w(static_cast<std::size_t>(size(rng)));
    std::string text;
    for (Wrench& v : w) {
      v = Wrench(g(rng), g(rng), g(rng));
      text += shortest(v.x()) + " " + shortest(v.y()) + " " + shortest(v.z()) + "\n";
    }
    const fs::path path = dir_ / "random.txt";
    write_file(path, text);
    const bool fc = force_closure(w);
    fc_count += fc;
    const RunResult r = run({"fc", "--wrenches", path.string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, fc ? "{\"force_closure\":true}\n" : "{\"force_closure\":false}\n") << text;
  }
  EXPECT_GT(fc_count, 0);
  EXPECT_LT(fc_count, 12);
}

TEST_F(CliTest, AtlasTwoFingers) {
  const fs::path out = dir_ / "a2";
  std::string npy_bytes, json_text;
  run_atlas(cat(cat({"atlas"}, kEllipse), {"--fingers", "2", "--res", "64", "--out", out.string()}),
            npy_bytes, json_text);
  if (HasFatalFailure()) return;
  Npy npy;
  parse_npy(npy_bytes, npy);
  if (HasFatalFailure()) return;
  EXPECT_EQ(npy.shape, (std::vector<std::size_t>{64, 64}));
  const auto curve = make_ellipse(4, 2.5);
  const Atlas atlas = compute_atlas(*curve, 0.3, atlas_request(2, 64));
  EXPECT_TRUE(npy.data == atlas.cells) << "atlas.npy differs from compute_atlas()";
  // Index [i1][i2], u = (i + 0.5) 2 pi / N, 1 where force-closure.
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      const std::uint8_t v = npy.data[static_cast<std::size_t>(i * 64 + j)];
      const std::vector<double> q{(i + 0.5) * kTwoPi / 64, (j + 0.5) * kTwoPi / 64};
      ASSERT_EQ(v, i != j && force_closure(grasp_map(*curve, q, 0.3)) ? 1 : 0) << i << "," << j;
    }
  EXPECT_NE(std::count(npy.data.begin(), npy.data.end(), 1), 0);

  const ordered_json j = ordered_json::parse(json_text);
  EXPECT_EQ(j.value("object", ""), "ellipse:4,2.5");
  EXPECT_EQ(j.value("mu", 0.0), 0.3);
  EXPECT_EQ(j.value("fingers", 0), 2);
  EXPECT_EQ(j.value("res", 0), 64);
  EXPECT_EQ(j.value("shape", std::vector<int>{}), (std::vector<int>{64, 64}));
}

// --no-figure: atlas.npy and atlas.json as with the figure, byte for byte, and no atlas.png.
TEST_F(CliTest, AtlasNoFigureWritesTheSameDataAndNoPng) {
  std::string npy, json, npy_bare, json_bare;
  const fs::path with = dir_ / "with", bare = dir_ / "bare";
  run_atlas(
      cat(cat({"atlas"}, kEllipse), {"--fingers", "3", "--res", "20", "--out", with.string()}), npy,
      json);
  run_atlas(cat(cat({"atlas"}, kEllipse),
                {"--fingers", "3", "--res", "20", "--out", bare.string(), "--no-figure"}),
            npy_bare, json_bare);
  if (HasFatalFailure()) return;
  EXPECT_TRUE(fs::is_regular_file(with / "atlas.png"));
  EXPECT_FALSE(fs::exists(bare / "atlas.png"));
  EXPECT_TRUE(npy == npy_bare);
  EXPECT_EQ(json, json_bare);
}

TEST_F(CliTest, AtlasThreeFingersVolumeAndSlice) {
  const auto curve = make_ellipse(4, 2.5);
  const int n = 24;
  const std::set<int> allowed{0, 1, 2, 3, 4, 5, 6, 7, 8};
  {
    const fs::path out = dir_ / "a3";
    std::string npy_bytes, json_text;
    run_atlas(
        cat(cat({"atlas"}, kEllipse), {"--fingers", "3", "--res", "24", "--out", out.string()}),
        npy_bytes, json_text);
    if (HasFatalFailure()) return;
    Npy npy;
    parse_npy(npy_bytes, npy);
    if (HasFatalFailure()) return;
    ASSERT_EQ(npy.shape, (std::vector<std::size_t>{24, 24, 24}));
    const Atlas atlas = compute_atlas(*curve, 0.3, atlas_request(3, n));
    EXPECT_TRUE(npy.data == atlas.cells) << "atlas.npy differs from compute_atlas()";
    std::set<int> seen;
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < n; ++k)
        for (int l = 0; l < n; ++l) {
          const int v = npy.data[static_cast<std::size_t>((i * n + k) * n + l)];
          seen.insert(v);
          ASSERT_TRUE(allowed.count(v)) << v << " at " << i << "," << k << "," << l;
          if (i == k || k == l || i == l) {
            ASSERT_EQ(v, 0) << "coincident cell " << i << "," << k << "," << l;
            continue;
          }
          // The bits of the FC contact modes at [i1][i2][i3].
          const std::vector<double> q{atlas_cell_u(i, n), atlas_cell_u(k, n), atlas_cell_u(l, n)};
          int expected = 0;
          for (const auto& m : api_modes(grasp_map(*curve, q, 0.3))) {
            if (m == std::vector<int>{1, 2}) expected |= 1;
            if (m == std::vector<int>{1, 3}) expected |= 2;
            if (m == std::vector<int>{2, 3}) expected |= 4;
            if (m == std::vector<int>{1, 2, 3}) expected |= 8;
          }
          ASSERT_EQ(v, expected) << i << "," << k << "," << l;
        }
    EXPECT_TRUE(seen.count(8)) << "no FC-3 cell";
    const ordered_json j = ordered_json::parse(json_text);
    EXPECT_EQ(j.value("fingers", 0), 3);
    EXPECT_EQ(j.value("res", 0), 24);
    EXPECT_EQ(j.value("shape", std::vector<int>{}), (std::vector<int>{24, 24, 24}));
  }
  {
    const fs::path out = dir_ / "slice";
    std::string npy_bytes, json_text;
    run_atlas(cat(cat({"atlas"}, kEllipse),
                  {"--fingers", "3", "--res", "24", "--slice", "1.0", "--out", out.string()}),
              npy_bytes, json_text);
    if (HasFatalFailure()) return;
    Npy npy;
    parse_npy(npy_bytes, npy);
    if (HasFatalFailure()) return;
    ASSERT_EQ(npy.shape, (std::vector<std::size_t>{24, 24}));
    const Atlas atlas = compute_atlas(*curve, 0.3, atlas_request(3, n, 1.0));
    EXPECT_TRUE(npy.data == atlas.cells) << "atlas.npy differs from compute_atlas(slice_u3 = 1)";
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(npy.data[static_cast<std::size_t>(i * n + i)], 0) << "coincident cell " << i;
      for (int k = 0; k < n; ++k)
        EXPECT_TRUE(allowed.count(npy.data[static_cast<std::size_t>(i * n + k)]));
    }
    const ordered_json j = ordered_json::parse(json_text);
    EXPECT_EQ(j.value("shape", std::vector<int>{}), (std::vector<int>{24, 24}));
    bool slice_recorded = false;
    for (const auto& item : j.items())
      slice_recorded |= item.key().find("slice") != std::string::npos && item.value().is_number() &&
                        item.value().get<double>() == 1.0;
    EXPECT_TRUE(slice_recorded) << json_text;
  }
}

TEST_F(CliTest, AtlasIsDeterministic) {
  for (const std::string fingers : {"2", "3"}) {
    std::string npy1, json1, npy2, json2;
    const auto args = [&](const std::string& name) {
      return cat(cat({"atlas"}, kEllipse),
                 {"--fingers", fingers, "--res", fingers == "2" ? "128" : "32", "--out",
                  (dir_ / name).string()});
    };
    run_atlas(args("first" + fingers), npy1, json1);
    run_atlas(args("second" + fingers), npy2, json2);
    EXPECT_FALSE(npy1.empty());
    EXPECT_TRUE(npy1 == npy2) << "atlas.npy differs between runs, " << fingers << " fingers";
    EXPECT_EQ(json1, json2);
    // The same directory again overwrites with the same bytes.
    run_atlas(args("first" + fingers), npy2, json2);
    EXPECT_TRUE(npy1 == npy2);
    EXPECT_EQ(json1, json2);
  }
}

TEST_F(CliTest, BadObject) {
  const fs::path missing = dir_ / "missing.txt", malformed = dir_ / "malformed.txt",
                 concave = dir_ / "concave.txt", clockwise = dir_ / "clockwise.txt";
  write_file(malformed, "0 0\n1 0\n1 x\n0 1\n");
  write_file(concave, "0 0\n2 0\n1 0.3\n2 2\n0 2\n");
  write_file(clockwise, "0 0\n0 1\n1 1\n1 0\n");
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases{
      {"cube:1", {"cube"}},
      {"ellipse:4", {"ellipse:4"}},
      {"ellipse:4,x", {"ellipse:4,x"}},
      {"ellipse:4,-1", {"ellipse:4,-1"}},
      {"ellipse:4,2.5,1", {"ellipse:4,2.5,1"}},
      {"ellipse:nan,2", {"ellipse:nan,2"}},
      {"circle:", {"circle:"}},
      {"circle:inf", {"circle:inf"}},
      {"superellipse:3,2,1", {"superellipse:3,2,1"}},
      {"superellipse:3,2,1e4", {"superellipse:3,2,10000", "≤ 1000"}},
      {"ellipse:1e7,1", {"ellipse:1e7,1", "absurd"}},
      {"circle:1e-7", {"circle:1e-7", "absurd"}},
      {"ellipse", {"ellipse"}},
      {"points:" + missing.string(), {missing.string()}},
      {"points:" + malformed.string(), {malformed.string(), "line 3"}},
      {"points:" + concave.string(), {concave.string()}},
      {"points:" + clockwise.string(), {clockwise.string()}},
  };
  for (const auto& [spec, needles] : cases) {
    expect_bad_input({"fc", "--object", spec, "--mu", "0.3", "--contacts", "0,2,4", "--json"},
                     needles);
    expect_bad_input({"atlas", "--object", spec, "--mu", "0.3", "--fingers", "2", "--res", "8",
                      "--out", (dir_ / "out").string()},
                     needles);
  }
}

TEST_F(CliTest, BadMu) {
  for (const std::string mu : {"0", "-1", "nan", "inf", "-inf", "abc", "0.3x", "1e400", "2e6"}) {
    expect_bad_input({"fc", "--object", "ellipse:4,2.5", "--mu", mu, "--contacts", "0,2,4"},
                     {"mu", mu});
    expect_bad_input({"atlas", "--object", "ellipse:4,2.5", "--mu", mu, "--fingers", "2", "--res",
                      "8", "--out", (dir_ / "out").string()},
                     {"mu", mu});
  }
}

TEST_F(CliTest, BadContacts) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases{
      {"0", {"--contacts"}},
      {"0.5,0.5", {"--contacts", "0.5"}},
      {"0,1,0", {"--contacts"}},
      {"0,6.283185307179586", {"--contacts"}},
      {"0,nan", {"--contacts", "nan"}},
      {"0,inf", {"--contacts", "inf"}},
      {"0,,1", {"--contacts"}},
      {"0,1,", {"--contacts"}},
      {"a,b", {"--contacts", "a"}},
      {"0,1e300", {"--contacts", "1e300", "absurd"}},
  };
  for (const auto& [contacts, needles] : cases)
    expect_bad_input(
        {"fc", "--object", "ellipse:4,2.5", "--mu", "0.3", "--contacts", contacts, "--json"},
        needles);
}

TEST_F(CliTest, BadAtlasParameters) {
  const std::string out = (dir_ / "out").string();
  const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> cases{
      {{"--fingers", "4", "--res", "8"}, {"--fingers", "4"}},
      {{"--fingers", "1", "--res", "8"}, {"--fingers", "1"}},
      {{"--fingers", "x", "--res", "8"}, {"--fingers", "x"}},
      {{"--fingers", "2", "--res", "0"}, {"--res", "0"}},
      {{"--fingers", "2", "--res", "1"}, {"--res", "1"}},
      {{"--fingers", "2", "--res", "-8"}, {"--res", "-8"}},
      {{"--fingers", "2", "--res", "100000"}, {"--res", "100000"}},
      {{"--fingers", "3", "--res", "100000"}, {"--res", "100000"}},
      {{"--fingers", "3", "--res", "2000"}, {"--res", "2000"}},
      {{"--fingers", "2", "--res", "8x"}, {"--res", "8x"}},
      {{"--fingers", "2", "--res", "8", "--slice", "1.0"}, {"--slice"}},
      {{"--fingers", "3", "--res", "8", "--slice", "nan"}, {"--slice", "nan"}},
      {{"--fingers", "3", "--res", "8", "--slice", "inf"}, {"--slice", "inf"}},
      {{"--fingers", "3", "--res", "8", "--slice", "abc"}, {"--slice", "abc"}},
      {{"--fingers", "3", "--res", "8", "--slice", "1e7"}, {"--slice", "1e7", "absurd"}},
  };
  for (const auto& [extra, needles] : cases)
    expect_bad_input(cat(cat(cat({"atlas"}, kEllipse), extra), {"--out", out}), needles);
  // An existing empty --out stays empty.
  fs::create_directories(out);
  expect_bad_input(cat(cat({"atlas"}, kEllipse), {"--fingers", "4", "--res", "8", "--out", out}),
                   {"--fingers"});
  EXPECT_TRUE(fs::is_empty(out));
}

TEST_F(CliTest, BadWrenchFile) {
  const fs::path two = dir_ / "two.txt", word = dir_ / "word.txt", empty = dir_ / "empty.txt",
                 comments = dir_ / "comments.txt", four = dir_ / "four.txt", nan = dir_ / "nan.txt",
                 missing = dir_ / "missing.txt";
  write_file(two, "1 0 0\n0 1\n0 0 1\n");
  write_file(word, "1 0 0\nhello\n");
  write_file(empty, "");
  write_file(comments, "# nothing here\n\n");
  write_file(four, "1 0 0 0\n");
  write_file(nan, "1 0 nan\n");
  for (const auto& [path, needles] :
       std::vector<std::pair<fs::path, std::vector<std::string>>>{{two, {two.string(), "line 2"}},
                                                                  {word, {word.string(), "line 2"}},
                                                                  {empty, {empty.string()}},
                                                                  {comments, {comments.string()}},
                                                                  {four, {four.string(), "line 1"}},
                                                                  {nan, {nan.string(), "nan"}},
                                                                  {missing, {missing.string()}}}) {
    expect_bad_input({"fc", "--wrenches", path.string()}, needles);
    if (path != missing) expect_bad_input({"fc", "--wrenches", "-"}, {}, path);
  }
  expect_bad_input({"fc", "--wrenches", "-"}, {"line 2"}, two);
}

TEST_F(CliTest, UnwritableOut) {
  const fs::path file = dir_ / "regular_file";
  write_file(file, "not a directory\n");
  const fs::path json_is_dir = dir_ / "json_is_dir", npy_is_dir = dir_ / "npy_is_dir";
  fs::create_directories(json_is_dir / "atlas.json");
  fs::create_directories(npy_is_dir / "atlas.npy");
  for (const fs::path& out :
       {file / "sub", file, fs::path("/proc/forbidden"), json_is_dir, npy_is_dir}) {
    const std::vector<std::string> needle =
        out == json_is_dir  ? std::vector<std::string>{"atlas.json"}
        : out == npy_is_dir ? std::vector<std::string>{"atlas.npy"}
                            : std::vector<std::string>{out.string()};
    expect_bad_input(
        cat(cat({"atlas"}, kEllipse), {"--fingers", "2", "--res", "8", "--out", out.string()}),
        needle);
  }
  EXPECT_EQ(read_file(file), "not a directory\n");
  EXPECT_FALSE(fs::exists(json_is_dir / "atlas.npy"));
}

TEST_F(CliTest, UnknownAndMissingFlags) {
  const std::string out = (dir_ / "out").string();
  expect_bad_input(
      {"fc", "--object", "ellipse:4,2.5", "--mu", "0.3", "--contacts", "0,2", "--bogus"},
      {"--bogus"});
  expect_bad_input(
      cat(cat({"atlas"}, kEllipse), {"--fingers", "2", "--res", "8", "--out", out, "--bogus"}),
      {"--bogus"});
  expect_bad_input({"fc", "--object", "ellipse:4,2.5", "--mu", "0.3"}, {"--contacts"});
  expect_bad_input({"fc", "--object", "ellipse:4,2.5", "--contacts", "0,2"}, {"--mu"});
  expect_bad_input({"fc", "--mu", "0.3", "--contacts", "0,2"}, {"--object"});
  expect_bad_input({"fc", "--wrenches"}, {"--wrenches"});
  expect_bad_input(cat(cat({"atlas"}, kEllipse), {"--fingers", "2", "--res", "8"}), {"--out"});
  expect_bad_input({"atlas", "--mu", "0.3", "--fingers", "2", "--res", "8", "--out", out},
                   {"--object"});
  expect_bad_input(
      {"atlas", "--object", "ellipse:4,2.5", "--fingers", "2", "--res", "8", "--out", out},
      {"--mu"});
  expect_bad_input(cat(cat({"atlas"}, kEllipse), {"--res", "8", "--out", out}), {"--fingers"});
  expect_bad_input(cat(cat({"atlas"}, kEllipse), {"--fingers", "2", "--out", out}), {"--res"});
  expect_bad_input({}, {});
}

TEST_F(CliTest, MessageStaysOnOneLine) {
  // Input that itself holds a newline is still reported on one line.
  expect_bad_input({"fc", "--object", "cube\n:1", "--mu", "0.3", "--contacts", "0,2"}, {"cube"});
  expect_bad_input({"fc", "--object", "ellipse:4,2.5", "--mu", "0.3\n", "--contacts", "0,2"},
                   {"--mu"});
}

}  // namespace
}  // namespace fingergait
