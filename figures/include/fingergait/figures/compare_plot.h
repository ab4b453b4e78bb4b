// The plot of `fingergait compare --plot`: two trajectories against time, drawn as an abstract
// scene (render/scene.h) for the project's renderer.
//
// Three panels, one above the other: θ (degrees), every finger's contact parameter u_i (rad;
// one colour per finger, broken where the finger is not in contact) and ε. Each shows
// trajectory a (thin, dark) over trajectory b (wide, light) and, in a strip under it, their
// difference a − b at a's row times with b interpolated there as the comparison takes it
// (record/compare.h: interpolate_at; times in no segment of b are left out). a's phases are
// shaded alternately behind every panel; where the trajectories part, a red vertical line
// marks the time. The strip's scale is its largest |a − b|, written beside it.
#pragma once

#include <string>
#include <vector>

#include "fingergait/record/compare.h"
#include "fingergait/render/scene.h"

namespace fingergait::figures {

struct ComparePlotOptions {
  int width = 1200;  // pixels, 400 … 8192
  int height = 900;  // pixels, 300 … 8192
};

struct ComparePlot {
  render::Scene scene;  // its view: world units = pixels, y up
  int width = 0, height = 0;
  // The largest |a − b| of each panel's strip, in the panel's unit (degrees for θ), in the
  // order θ, u, ε; 0 where nothing could be compared.
  std::vector<double> largest_difference;
};

// The plot of a against b (comparison: compare_trajectories(a, b) for the mark where they
// part), captioned `label_a` and `label_b` (the file names). Throws std::invalid_argument for
// a size out of range or tables of different hands, InputError (core/error.h) for a table
// without rows or a value of a magnitude above 1e100, which no run holds and no plot scales.
ComparePlot compare_plot(const record::TrajectoryTable& a, const record::TrajectoryTable& b,
                         const record::Comparison& comparison, const std::string& label_a,
                         const std::string& label_b, const ComparePlotOptions& options = {});

}  // namespace fingergait::figures
