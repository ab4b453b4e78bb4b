// fingergait fc: the force-closure verdict, FC contact modes and margin of one grasp.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.h"
#include "fingergait/core/curve.h"
#include "fingergait/core/error.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/grasp_modes.h"
#include "fingergait/core/io.h"
#include "fingergait/core/wrench.h"
#include "fingergait/core/wrench_io.h"
#include "parse.h"

namespace fingergait::cli {
namespace {

// Each absent unless given: a flag given an empty value is refused as that value.
struct FcOptions {
  std::optional<std::string> object, mu, contacts, wrenches;
  bool json = false;
};

// The wrenches of --wrenches: a file, or standard input for "-" (wrench_io.h).
std::vector<Wrench> wrenches_from(const std::string& path) {
  if (path != "-") return read_wrenches(path);
  std::string text;
  char buffer[65536];
  // At most a little over the reader's limit, which then refuses it.
  while (text.size() <= (std::size_t{16} << 20) &&
         (std::cin.read(buffer, sizeof buffer) || std::cin.gcount() > 0)) {
    text.append(buffer, static_cast<std::size_t>(std::cin.gcount()));
  }
  if (std::cin.bad()) throw InputError("standard input: read error");
  return parse_wrenches(text, "standard input");
}

// "U1,U2,…": contacts finite, at most 1e6 in magnitude and pairwise distinct on the circle S¹
// (check_contacts, grasp_modes.h).
std::vector<double> parse_contacts(const std::string& text) {
  const std::vector<double> q = parse_double_list(text, "--contacts");
  check_contacts(q, "--contacts");
  return q;
}

int run_fc(const FcOptions& opt) {
  if (opt.wrenches) {
    if (opt.object || opt.mu || opt.contacts)
      throw InputError("--wrenches cannot be combined with --object, --mu or --contacts");
    if (opt.wrenches->empty())
      throw InputError("--wrenches: empty file name (give a file, or - for standard input)");
    const std::vector<Wrench> w = wrenches_from(*opt.wrenches);
    nlohmann::ordered_json out;
    out["force_closure"] = force_closure(w);
    std::cout << out.dump() << '\n';
    return 0;
  }
  if (!opt.object) throw InputError("fc needs --object (or --wrenches)");
  if (!opt.mu) throw InputError("fc needs --mu");
  if (!opt.contacts) throw InputError("fc needs --contacts");
  const std::shared_ptr<const Curve> curve = parse_object_spec(*opt.object);
  const double mu = parse_mu(*opt.mu);
  const std::vector<double> q = parse_contacts(*opt.contacts);

  const std::vector<Wrench> w = grasp_map(*curve, q, mu);
  const bool fc = force_closure(w);
  const std::vector<ContactMask> modes = fc ? fc_grasp_id(w) : std::vector<ContactMask>{};
  const double eps = epsilon_l1(w, curve->max_radius());

  std::vector<std::vector<int>> mode_lists;
  for (const ContactMask m : modes) {
    std::vector<int> c = contacts_of(m);
    for (int& i : c) ++i;
    mode_lists.push_back(std::move(c));
  }
  if (opt.json) {
    nlohmann::ordered_json out;
    out["force_closure"] = fc;
    out["modes"] = mode_lists;
    out["epsilon"] = eps;
    std::cout << out.dump() << '\n';
    return 0;
  }
  std::cout << "grasp of " << curve->spec() << " with mu = " << format_double(mu)
            << " at u = " << *opt.contacts << ": " << (fc ? "force-closure" : "not force-closure")
            << '\n';
  if (fc) {
    std::cout << "FC contact modes (minimal force-closure finger sets):";
    for (const auto& c : mode_lists) {
      std::cout << " {";
      for (std::size_t k = 0; k < c.size(); ++k) std::cout << (k ? "," : "") << c[k];
      std::cout << '}';
    }
    std::cout << '\n';
  }
  std::cout << "epsilon (Ferrari-Canny L1, moments / rho = " << format_double(curve->max_radius())
            << "): " << format_double(eps) << '\n';
  return 0;
}

}  // namespace

Command add_fc_command(CLI::App& app) {
  auto opt = std::make_shared<FcOptions>();
  CLI::App* fc = app.add_subcommand("fc", "Force closure of one grasp");
  fc->add_option("--object", opt->object,
                 "Object SPEC: ellipse:A,B circle:R superellipse:A,B,P points:FILE");
  fc->add_option("--mu", opt->mu, "Coulomb friction coefficient (> 0)");
  fc->add_option("--contacts", opt->contacts, "Contact parameters U1,U2[,...,Un]");
  fc->add_flag("--json", opt->json, "Print one JSON object");
  fc->add_option("--wrenches", opt->wrenches, "File of 'fx fy tau' lines, or - for standard input");
  return [fc, opt] { return fc->parsed() ? run_fc(*opt) : -1; };
}

}  // namespace fingergait::cli
