// fingergait compare: do two trajectory.csv files agree within the per-column tolerances?
// Exit 0 when they do, 1 when they part (the first row and column where they do), 2 for a
// file that cannot be read.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>

#include "commands.h"
#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/sim/compare.h"
#include "parse.h"

namespace fingergait::cli {
namespace {

struct CompareOptions {
  std::string a, b;
  std::string scale = "1";
};

// A tolerance as people write it: 1e-7 rather than 1e-07.
std::string format_tolerance(double x) {
  std::string s = format_double(x);
  for (const char* from : {"e-0", "e+0"})
    if (const std::size_t at = s.find(from); at != std::string::npos) s.erase(at + 2, 1);
  return s;
}

std::string cell_text(const std::string& text) { return text.empty() ? "(empty)" : text; }

// "(row R, line L)": rows are counted from 1 after the header, so row R is line R + 1.
std::string where(const sim::CellDeviation& d) {
  return "t = " + format_double(d.t) + " (row " + std::to_string(d.row + 1) + ", line " +
         std::to_string(d.row + 2) + ")";
}

// A trajectory file; devices and pipes are refused before reading, since a device such as
// /dev/zero never ends.
sim::TrajectoryTable read_table(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) &&
      !std::filesystem::is_directory(status)) {
    throw InputError(path + ": not a regular file, not a trajectory.csv");
  }
  return sim::read_trajectory_csv(path);
}

int run_compare(const CompareOptions& opt) {
  const double scale = parse_bounded_double(opt.scale, "--tolerance-scale");
  if (scale < 0.0)
    throw InputError("--tolerance-scale: expected a number >= 0, got '" + opt.scale + "'");
  const sim::CompareTolerances tolerances = sim::CompareTolerances{}.scaled(scale);
  const sim::TrajectoryTable a = read_table(opt.a);
  const sim::TrajectoryTable b = read_table(opt.b);
  const sim::Comparison c = sim::compare_trajectories(a, b, tolerances);

  // They part: the first row and column, both values and the tolerance applied.
  if (const auto& d = c.first_difference) {
    std::string line = "trajectories part at " + where(*d);
    if (d->missing_row) {
      line += ": " + (d->a.empty() ? opt.a : opt.b) + " ends after " + std::to_string(d->row) +
              " rows, " + (d->a.empty() ? opt.b : opt.a) + " has " +
              std::to_string(d->a.empty() ? c.rows_b : c.rows_a);
    } else {
      line += ", column " + d->column_name + ": " + cell_text(d->a) + " vs " + cell_text(d->b);
      if (d->exact)
        line += ", exact";
      else
        line += ", tolerance " + format_tolerance(d->tolerance) +
                (d->floor > 0.0 ? " (or both below " + format_tolerance(d->floor) + ")" : "");
    }
    std::printf("%s\n", line.c_str());
    return 1;
  }

  // They agree: say how closely.
  if (c.identical) {
    std::printf("identical (%zu rows)\n", c.rows_a);
  } else if (const auto& l = c.largest) {
    std::printf(
        "within tolerance (largest relative deviation %.3g of tolerance in column %s: "
        "%s vs %s at %s; %zu rows)\n",
        c.largest_ratio, l->column_name.c_str(), l->a.c_str(), l->b.c_str(), where(*l).c_str(),
        c.rows_a);
  } else {
    std::printf("within tolerance (only residuals below %s differ; %zu rows)\n",
                format_tolerance(tolerances.residual.floor).c_str(), c.rows_a);
  }
  return 0;
}

}  // namespace

Command add_compare_command(CLI::App& app) {
  auto opt = std::make_shared<CompareOptions>();
  CLI::App* c = app.add_subcommand(
      "compare",
      "Compare two trajectory.csv files with per-column tolerances (exit 0: they agree, "
      "1: they part, 2: bad file)");
  c->add_option("a", opt->a, "First trajectory.csv")->required();
  c->add_option("b", opt->b, "Second trajectory.csv")->required();
  c->add_option("--tolerance-scale", opt->scale,
                "Multiply every tolerance by S >= 0 (0: numbers must be equal); default 1")
      ->type_name("S");
  return [c, opt] { return c->parsed() ? run_compare(*opt) : -1; };
}

}  // namespace fingergait::cli
