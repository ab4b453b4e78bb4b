// fingergait view: write DIR/view.html (figures/view_page.h), a run's self-contained player
// page, from DIR/scenario.yaml, DIR/trajectory.csv and, where present, DIR/plan.json, without
// simulating; --out writes it elsewhere. Also the page `run` and `plan` write (commands.h).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.h"
#include "fingergait/core/error.h"
#include "fingergait/figures/view_page.h"

namespace fingergait::cli {

void write_view_page(const std::string& dir, const std::string& out, const std::string& shown) {
  const std::size_t bytes = figures::write_view(dir, out);
  std::printf("wrote %s (%.1f kB)\n", shown.c_str(), static_cast<double>(bytes) / 1000.0);
}

namespace {

struct ViewOptions {
  std::string dir, out;
};

int run_view(const ViewOptions& opt) {
  if (!std::filesystem::is_directory(opt.dir))
    throw InputError("DIR '" + opt.dir + "' is not a directory");
  const std::string out =
      opt.out.empty() ? (std::filesystem::path(opt.dir) / "view.html").string() : opt.out;
  if (std::filesystem::is_directory(out))
    throw InputError("--out '" + out + "' is a directory, not a file");
  write_view_page(opt.dir, out, out);
  return 0;
}

}  // namespace

Command add_view_command(CLI::App& app) {
  auto opt = std::make_shared<ViewOptions>();
  CLI::App* v = app.add_subcommand(
      "view", "Write DIR/view.html, a page that plays the run in a browser (one file, no network)");
  v->add_option("dir", opt->dir, "Directory of a run (fingergait run --out)")->required();
  v->add_option("--out", opt->out, "Write the page here instead of DIR/view.html");
  return [v, opt] { return v->parsed() ? run_view(*opt) : -1; };
}

}  // namespace fingergait::cli
