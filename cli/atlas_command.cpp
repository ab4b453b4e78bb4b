// fingergait atlas: the FC contact modes of every cell of a C_2 map or a C_3 volume/slice.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.h"
#include "fingergait/core/atlas.h"
#include "fingergait/core/curve.h"
#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/core/output_dir.h"
#include "fingergait/figures/atlas_figure.h"
#include "fingergait/render/gl_context.h"
#include "fingergait/render/png_writer.h"
#include "fingergait/render/renderer.h"
#include "fingergait/render/renderer_thread.h"
#include "interrupt.h"
#include "parse.h"
#include "progress.h"

namespace fingergait::cli {
namespace {

struct AtlasOptions {
  std::string object, mu, out;
  std::optional<std::string> slice;  // absent unless given
  int fingers = 0;
  int res = 0;
  std::string gl;          // --gl osmesa|egl; empty: automatic
  bool no_figure = false;  // --no-figure: atlas.npy and atlas.json only
};

nlohmann::ordered_json atlas_json(const Curve& curve, double mu, const AtlasRequest& req,
                                  const Atlas& atlas) {
  nlohmann::ordered_json j;
  j["object"] = curve.spec();
  j["mu"] = mu;
  j["fingers"] = req.fingers;
  j["res"] = req.res;
  j["slice_u3"] = req.slice_u3 ? nlohmann::ordered_json(*req.slice_u3) : nullptr;
  j["shape"] = atlas.shape;
  j["dtype"] = "uint8";
  j["cell_u"] = "u = (i + 0.5) * 2 * pi / res";
  if (req.fingers == 2) {
    j["index"] = "[i1][i2]";
    j["values"] = {{"1", "fingers {1,2} force-closure"}, {"0", "not force-closure"}};
  } else {
    j["index"] = req.slice_u3 ? "[i1][i2], u3 = slice_u3" : "[i1][i2][i3]";
    j["values"] = {{"1", "fingers {1,2} force-closure"},
                   {"2", "fingers {1,3} force-closure"},
                   {"4", "fingers {2,3} force-closure"},
                   {"8", "{1,2,3} is an FC-3 mode (no pair force-closure)"},
                   {"0", "not force-closure (or two contacts coincide)"}};
  }
  const AtlasCounts& c = atlas.counts;
  j["counts"] = {{"cells", c.cells}, {"force_closure", c.force_closure}};
  if (req.fingers == 3) {
    j["counts"]["F12"] = c.by_bit[0];
    j["counts"]["F13"] = c.by_bit[1];
    j["counts"]["F23"] = c.by_bit[2];
    j["counts"]["F123"] = c.by_bit[3];
    j["counts"]["gait_transition"] = c.gait_transition;
  }
  return j;
}

// The figure of the atlas (figures/atlas_figure.h: Fig. 2, 4 or 6), drawn offscreen.
render::ImageRgba8 draw_figure(render::RendererThread& renderer, const Curve& curve, double mu,
                               const AtlasRequest& req, const Atlas& atlas) {
  const figures::AtlasFigure fig = figures::atlas_figure(curve, mu, req, atlas);
  FINGERGAIT_DEMAND(fig.width == figures::AtlasFigureOptions{}.width &&
                    fig.height == figures::AtlasFigureOptions{}.height);
  return renderer.draw(fig.scene);
}

// Writes atlas.npy, atlas.json and atlas.png into the staging directory and moves them
// into --out together (output_dir.h): a failure leaves --out as it was.
void write_outputs(OutputDir& out, const Atlas& atlas, const std::string& json,
                   const render::ImageRgba8* image) {
  const std::filesystem::path& dir = out.staging();
  const std::string header = npy_header_uint8(atlas.shape);
  write_file_atomic(dir / "atlas.npy",
                    {std::span<const char>(header.data(), header.size()),
                     std::span<const char>(reinterpret_cast<const char*>(atlas.cells.data()),
                                           atlas.cells.size())});
  write_file_atomic(dir / "atlas.json", json);
  if (image != nullptr) try {
      // zlib level 1: a flat-coloured figure compresses well anyway, and faster.
      render::write_png(dir / "atlas.png", *image,
                        render::PngOptions{.compression_level = 1, .fast_filter = true});
    } catch (const render::PngError& e) {
      throw InputError(std::string("--out: ") + e.what());
    }
  out.commit();
}

int run_atlas(const AtlasOptions& opt) {
  if (!opt.gl.empty()) render::set_default_gl_backend(*render::parse_gl_backend(opt.gl));  // --gl
  const auto t0 = std::chrono::steady_clock::now();
  if (opt.object.empty()) throw InputError("atlas needs --object");
  if (opt.mu.empty()) throw InputError("atlas needs --mu");
  if (opt.out.empty()) throw InputError("atlas needs --out");
  const std::shared_ptr<const Curve> curve = parse_object_spec(opt.object);
  const double mu = parse_mu(opt.mu);
  AtlasRequest req;
  req.fingers = opt.fingers;
  req.res = opt.res;
  if (opt.slice) req.slice_u3 = parse_bounded_double(*opt.slice, "--slice");
  OutputDir out(opt.out, "--out");  // an unwritable --out is refused before the sweep
  const StopSignals signals;        // a signal abandons the atlas (interrupt.h)
  check_atlas_request(mu, req);     // before the renderer starts
  // The figure's renderer, set up on its own thread while the cells are swept (llvmpipe's
  // first context costs about what the figure's drawing does; renderer_thread.h).
  std::optional<render::RendererThread> renderer;
  if (!opt.no_figure) {
    const figures::AtlasFigureOptions fig;
    renderer.emplace(render::RendererOptions{fig.width, fig.height, 4}, render::opaque_warm_up());
  }

  std::optional<ProgressBar> bar;
  bar.emplace("atlas");
  struct Abandoned {};  // thrown from the progress callback on a signal
  std::optional<Atlas> computed;
  try {
    computed = compute_atlas(*curve, mu, req, [&](double f) {
      bar->update(f);
      if (stop_requested()) throw Abandoned{};
    });
  } catch (const Abandoned&) {
    bar.reset();
    abandoned_on_signal(opt.out);
    return kInterruptedExitCode;
  }
  const Atlas& atlas = *computed;
  bar.reset();
  const auto t1 = std::chrono::steady_clock::now();

  // Drawn before any file is written: a renderer failure leaves nothing behind.
  std::optional<render::ImageRgba8> image;
  if (renderer) image = draw_figure(*renderer, *curve, mu, req, atlas);
  const auto t2 = std::chrono::steady_clock::now();
  if (abandoned_on_signal(opt.out)) return kInterruptedExitCode;
  write_outputs(out, atlas, atlas_json(*curve, mu, req, atlas).dump(2) + "\n",
                image ? &*image : nullptr);
  const auto t3 = std::chrono::steady_clock::now();

  const AtlasCounts& c = atlas.counts;
  std::printf("atlas of %s, mu = %s, %d fingers, %zu cells: %.2f%% force-closure",
              curve->spec().c_str(), format_double(mu).c_str(), req.fingers,
              static_cast<std::size_t>(c.cells), 100.0 * c.force_closure / c.cells);
  if (req.fingers == 3)
    std::printf(
        " (F12 %llu, F13 %llu, F23 %llu, F123 %llu, gait transition %llu)",
        static_cast<unsigned long long>(c.by_bit[0]), static_cast<unsigned long long>(c.by_bit[1]),
        static_cast<unsigned long long>(c.by_bit[2]), static_cast<unsigned long long>(c.by_bit[3]),
        static_cast<unsigned long long>(c.gait_transition));
  const double sweep = std::chrono::duration<double>(t1 - t0).count();
  const double draw = std::chrono::duration<double>(t2 - t1).count();
  const double write = std::chrono::duration<double>(t3 - t2).count();
  if (image) {
    std::printf(
        "\nwrote %s/atlas.npy, atlas.json and atlas.png; sweep %.3f s (%.1f M cells/s), figure "
        "%.3f s, write %.3f s\n",
        opt.out.c_str(), sweep, c.cells / sweep * 1e-6, draw, write);
  } else {
    std::printf(
        "\nwrote %s/atlas.npy and atlas.json; sweep %.3f s (%.1f M cells/s), write %.3f s\n",
        opt.out.c_str(), sweep, c.cells / sweep * 1e-6, write);
  }
  return 0;
}

}  // namespace

Command add_atlas_command(CLI::App& app) {
  auto opt = std::make_shared<AtlasOptions>();
  CLI::App* a = app.add_subcommand("atlas", "Map the force-closure regions of C_2 or C_3");
  a->add_option("--object", opt->object, "Object SPEC")->required();
  a->add_option("--mu", opt->mu, "Coulomb friction coefficient (> 0)")->required();
  a->add_option("--fingers", opt->fingers, "2 or 3")->required();
  a->add_option("--res", opt->res, "Cells per axis N")->required();
  a->add_option("--out", opt->out, "Output directory")->required();
  a->add_option("--gl", opt->gl, "OpenGL backend: osmesa (default) or egl (surfaceless)")
      ->check(CLI::IsMember({"osmesa", "egl"}));
  a->add_option("--slice", opt->slice, "Fixed u3 (3 fingers): write the (N, N) slice");
  a->add_flag("--no-figure", opt->no_figure,
              "Write atlas.npy and atlas.json only (no atlas.png, no OpenGL)");
  return [a, opt] { return a->parsed() ? run_atlas(*opt) : -1; };
}

}  // namespace fingergait::cli
