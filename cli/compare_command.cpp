// fingergait compare: do two trajectory.csv files agree within the per-column tolerances?
// Exit 0 when they do, 1 when they part (the first row and column where they do), 2 for a
// file that cannot be read.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <system_error>

#include "commands.h"
#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/figures/compare_plot.h"
#include "fingergait/record/compare.h"
#include "fingergait/render/png_writer.h"
#include "fingergait/render/renderer.h"
#include "parse.h"

namespace fingergait::cli {
namespace {

struct CompareOptions {
  std::string a, b;
  std::string scale = "1";
  bool json = false;
  std::string plot;  // --plot FILE.png
  std::string size = "1200x900";
};

// --plot: both trajectories' θ, u_i and ε against t with their difference, drawn by the
// project's renderer (figures/compare_plot.h) and written atomically.
void write_plot(const CompareOptions& opt, const record::TrajectoryTable& a,
                const record::TrajectoryTable& b, const record::Comparison& c) {
  FrameSize size;
  try {
    size = parse_frame_size(opt.size);
  } catch (const InputError& e) {
    std::string what = e.what();
    if (what.rfind("--size", 0) == 0) what.replace(0, 6, "--plot-size");
    throw InputError(what);
  }
  if (size.width < 400 || size.height < 300)
    throw InputError("--plot-size: expected at least 400x300, got '" + opt.size + "'");
  const figures::ComparePlot plot =
      figures::compare_plot(a, b, c, opt.a, opt.b, {size.width, size.height});
  render::Renderer renderer(render::RendererOptions{plot.width, plot.height, 4});
  try {
    render::write_png(opt.plot, renderer.draw(plot.scene),
                      render::PngOptions{.compression_level = 6});
  } catch (const render::PngError& e) {
    throw InputError("--plot: " + std::string(e.what()));
  }
}

// A tolerance as people write it: 1e-7 rather than 1e-07.
std::string format_tolerance(double x) {
  std::string s = format_double(x);
  for (const char* from : {"e-0", "e+0"})
    if (const std::size_t at = s.find(from); at != std::string::npos) s.erase(at + 2, 1);
  return s;
}

std::string cell_text(const std::string& text) { return text.empty() ? "(empty)" : text; }

// "t = T (row R, line L)": rows are counted from 1 after the header, so row R is line R + 1;
// the row is of the file not interpolated, named when the other one is.
std::string where(const record::CellDeviation& d, const CompareOptions& opt) {
  const std::string file = d.interpolated == 'a'   ? opt.b + " "
                           : d.interpolated == 'b' ? opt.a + " "
                                                   : "";
  return "t = " + format_double(d.t) + " (" + file + "row " + std::to_string(d.row + 1) +
         ", line " + std::to_string(d.row + 2) + ")";
}

// A trajectory file; devices and pipes are refused before reading, since a device such as
// /dev/zero never ends.
record::TrajectoryTable read_table(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) &&
      !std::filesystem::is_directory(status)) {
    throw InputError(path + ": not a regular file, not a trajectory.csv");
  }
  return record::read_trajectory_csv(path);
}

// "not compared (not recorded in an older trajectory.csv layout): mu_critical\n", or "" when
// every column was compared.
std::string not_recorded_line(const record::Comparison& c) {
  if (c.not_recorded.empty()) return "";
  std::string line = "not compared (not recorded in an older trajectory.csv layout):";
  for (std::size_t k = 0; k < c.not_recorded.size(); ++k)
    line += (k == 0 ? " " : ", ") + c.not_recorded[k];
  return line + "\n";
}

// The largest deviation of each column group, one line each.
std::string group_table(const record::Comparison& c) {
  std::string out = "largest deviation per column group:\n";
  char line[256];
  for (const record::GroupDeviation& g : c.groups) {
    if (g.below_floor)
      std::snprintf(line, sizeof line, "  %-9s %10.3g  both below the floor %-8s at t = %s (%s)\n",
                    g.group.c_str(), g.largest, format_tolerance(g.tolerance).c_str(),
                    format_double(g.t).c_str(), g.column.c_str());
    else
      std::snprintf(line, sizeof line, "  %-9s %10.3g  %5.3f of tolerance %-8s at t = %s (%s)\n",
                    g.group.c_str(), g.largest, g.ratio, format_tolerance(g.tolerance).c_str(),
                    format_double(g.t).c_str(), g.column.c_str());
    out += line;
  }
  return out;
}

nlohmann::json deviation_json(const record::CellDeviation& d) {
  nlohmann::json j;
  j["t"] = d.t;
  j["row"] = d.row + 1;
  j["column"] = d.missing_row ? nlohmann::json(nullptr) : nlohmann::json(d.column_name);
  j["a"] = d.a;
  j["b"] = d.b;
  j["interpolated"] = d.interpolated == 0 ? nlohmann::json(nullptr)
                                          : nlohmann::json(std::string(1, d.interpolated));
  j["event"] = d.event;
  j["missing_row"] = d.missing_row;
  j["exact"] = d.exact;
  j["deviation"] = d.deviation;
  j["tolerance"] = d.tolerance;
  return j;
}

int run_compare(const CompareOptions& opt) {
  const double scale = parse_bounded_double(opt.scale, "--tolerance-scale");
  if (scale < 0.0)
    throw InputError("--tolerance-scale: expected a number >= 0, got '" + opt.scale + "'");
  const record::CompareTolerances tolerances = record::CompareTolerances{}.scaled(scale);
  const record::TrajectoryTable a = read_table(opt.a);
  const record::TrajectoryTable b = read_table(opt.b);
  const record::Comparison c = record::compare_trajectories(a, b, tolerances);
  if (!opt.plot.empty()) write_plot(opt, a, b, c);

  if (opt.json) {
    nlohmann::json j;
    j["agree"] = !c.first_difference.has_value();
    j["identical"] = c.identical;
    j["rows"] = {c.rows_a, c.rows_b};
    j["events"] = c.events;
    j["not_recorded"] = c.not_recorded;
    j["first_difference"] =
        c.first_difference ? deviation_json(*c.first_difference) : nlohmann::json(nullptr);
    j["groups"] = nlohmann::json::array();
    for (const record::GroupDeviation& g : c.groups)
      j["groups"].push_back({{"group", g.group},
                             {"largest", g.largest},
                             {"ratio", g.ratio},
                             {"t", g.t},
                             {"column", g.column},
                             {"tolerance", g.tolerance},
                             {"below_floor", g.below_floor}});
    std::printf("%s\n", j.dump(2).c_str());
    return c.first_difference ? 1 : 0;
  }

  // They part: the first time and column, both values (one interpolated at the other's row
  // time) and the tolerance applied; then the table.
  if (const auto& d = c.first_difference) {
    std::string line = "trajectories part at " + where(*d, opt);
    if (d->missing_row) {
      line += ": " + (d->a.empty() ? opt.a : opt.b) + " ends before, " +
              (d->a.empty() ? opt.b : opt.a) + " goes on (" + std::to_string(c.rows_a) + " and " +
              std::to_string(c.rows_b) + " rows)";
    } else {
      line += ", column " + d->column_name + ": " + cell_text(d->a) +
              (d->interpolated == 'a' ? " (interpolated)" : "") + " vs " + cell_text(d->b) +
              (d->interpolated == 'b' ? " (interpolated)" : "");
      if (d->event && d->column_name == "t")
        line += ": an event at two times, tolerance " + format_tolerance(d->tolerance);
      else if (d->event)
        line += ": an event in one and not the other";
      else if (d->exact)
        line += ", exact";
      else
        line += ", tolerance " + format_tolerance(d->tolerance) +
                (d->floor > 0.0 ? " (or both below " + format_tolerance(d->floor) + ")" : "");
    }
    std::printf("%s\n%s%s", line.c_str(), not_recorded_line(c).c_str(), group_table(c).c_str());
    return 1;
  }

  // They agree: say how closely.
  if (c.identical) {
    std::printf("identical (%zu rows)\n%s", c.rows_a, not_recorded_line(c).c_str());
    return 0;
  }
  if (const auto& l = c.largest) {
    std::printf(
        "within tolerance (largest relative deviation %.3g of tolerance in column %s at t = %s; "
        "%zu and %zu rows, %zu segments)\n",
        c.largest_ratio, l->column_name.c_str(), format_double(l->t).c_str(), c.rows_a, c.rows_b,
        c.events);
  } else {
    std::printf("within tolerance (%zu and %zu rows, %zu segments)\n", c.rows_a, c.rows_b,
                c.events);
  }
  std::printf("%s%s", not_recorded_line(c).c_str(), group_table(c).c_str());
  return 0;
}

}  // namespace

Command add_compare_command(CLI::App& app) {
  auto opt = std::make_shared<CompareOptions>();
  CLI::App* c = app.add_subcommand(
      "compare",
      "Compare two trajectory.csv files in time, with per-column tolerances (exit 0: they "
      "agree, 1: they part, 2: bad file)");
  c->add_option("a", opt->a, "First trajectory.csv")->required();
  c->add_option("b", opt->b, "Second trajectory.csv")->required();
  c->add_flag("--json", opt->json, "Print the comparison as one JSON object");
  c->add_option("--plot", opt->plot,
                "Also draw both trajectories' theta, u and epsilon against t, with their "
                "difference, into FILE.png")
      ->type_name("FILE.png");
  c->add_option("--plot-size", opt->size, "The plot's size WxH (default 1200x900)");
  c->add_option("--tolerance-scale", opt->scale,
                "Multiply every tolerance by S >= 0 (0: numbers must be equal); default 1")
      ->type_name("S");
  return [c, opt] { return c->parsed() ? run_compare(*opt) : -1; };
}

}  // namespace fingergait::cli
