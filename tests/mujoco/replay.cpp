#include "replay.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace fingergait::mujoco_test {
namespace {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

struct Ctrl {
  std::vector<double> t;
  std::vector<std::vector<double>> rows;
};

Ctrl read_ctrl(const std::filesystem::path& file, int nu) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::string line;
  std::getline(in, line);  // the header
  Ctrl c;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    if (static_cast<int>(v.size()) != nu + 1) throw std::runtime_error("ctrl.csv: bad row " + line);
    c.t.push_back(v[0]);
    c.rows.emplace_back(v.begin() + 1, v.end());
  }
  if (c.t.empty()) throw std::runtime_error("ctrl.csv: no rows");
  return c;
}

// Linear interpolation at t: between the last row at or before t and the next later one.
void interpolate(const Ctrl& c, double t, std::size_t& k, double* out) {
  while (k + 1 < c.t.size() && c.t[k + 1] <= t) ++k;
  std::size_t next = k + 1;
  if (t < c.t[k] || next >= c.t.size()) {
    std::copy(c.rows[k].begin(), c.rows[k].end(), out);
    return;
  }
  const double s = (t - c.t[k]) / (c.t[next] - c.t[k]);
  for (std::size_t j = 0; j < c.rows[k].size(); ++j)
    out[j] = c.rows[k][j] + s * (c.rows[next][j] - c.rows[k][j]);
}

PoseError error_at(const mjData* d, const sim::TrajectoryRow& row) {
  return PoseError{d->time, d->qpos[2] - row.X_WO.theta,
                   std::hypot(d->qpos[0] - row.X_WO.p.x(), d->qpos[1] - row.X_WO.p.y())};
}

}  // namespace

Replay replay(const std::filesystem::path& out, const std::vector<sim::TrajectoryRow>& rows,
              long trace_every) {
  char error[1000] = "";
  std::unique_ptr<mjModel, ModelDeleter> m(
      mj_loadXML((out / "model.xml").c_str(), nullptr, error, sizeof error));
  if (!m) throw std::runtime_error(std::string("mj_loadXML: ") + error);
  std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));
  const int key = mj_name2id(m.get(), mjOBJ_KEY, "start");
  if (key < 0) throw std::runtime_error("model.xml has no keyframe 'start'");
  mj_resetDataKeyframe(m.get(), d.get(), key);
  const Ctrl ctrl = read_ctrl(out / "ctrl.csv", m->nu);

  Replay r;
  std::size_t k = 0, row = 0;
  const double t_end = rows.back().t;
  while (true) {
    // The rows around data.time, for the pose the run had then.
    while (row + 1 < rows.size() && rows[row + 1].t <= d->time) {
      // A phase's last row passed: its pose against MuJoCo's now.
      if (rows[row + 1].phase != rows[row].phase)
        r.phase_ends.push_back(error_at(d.get(), rows[row]));
      ++row;
    }
    if (d->time >= t_end) break;
    {
      const sim::TrajectoryRow& a = rows[row];
      const sim::TrajectoryRow& b = rows[std::min(row + 1, rows.size() - 1)];
      const double s = b.t > a.t ? std::clamp((d->time - a.t) / (b.t - a.t), 0.0, 1.0) : 0.0;
      const double theta = a.X_WO.theta + s * (b.X_WO.theta - a.X_WO.theta);
      const double x = a.X_WO.p.x() + s * (b.X_WO.p.x() - a.X_WO.p.x());
      const double y = a.X_WO.p.y() + s * (b.X_WO.p.y() - a.X_WO.p.y());
      const PoseError e{d->time, d->qpos[2] - theta, std::hypot(d->qpos[0] - x, d->qpos[1] - y)};
      if (std::abs(e.dtheta) > std::abs(r.largest_dtheta.dtheta)) r.largest_dtheta = e;
      if (e.dxy > r.largest_dxy.dxy) r.largest_dxy = e;
    }
    interpolate(ctrl, d->time, k, d->ctrl);
    mj_step(m.get(), d.get());
    ++r.steps;
    for (int c = 0; c < d->ncon; ++c) {
      mjtNum f[6];
      mj_contactForce(m.get(), d.get(), c, f);
      r.largest_contact_force = std::max(r.largest_contact_force, static_cast<double>(f[0]));
    }
    if (trace_every > 0 && r.steps % trace_every == 0) {
      std::fprintf(stderr, "t %.4f theta %+.5f (run %+.5f) ncon %d:", d->time, d->qpos[2],
                   rows[row].X_WO.theta, d->ncon);
      for (int c = 0; c < d->ncon; ++c) {
        mjtNum f[6];
        mj_contactForce(m.get(), d.get(), c, f);
        std::fprintf(stderr, " [%s/%s %.1f %.1f d%.2g]",
                     mj_id2name(m.get(), mjOBJ_GEOM, d->contact[c].geom1),
                     mj_id2name(m.get(), mjOBJ_GEOM, d->contact[c].geom2), f[0], f[1],
                     d->contact[c].dist);
      }
      std::fprintf(stderr, "\n");
    }
    if (!std::isfinite(d->qpos[0]) || !std::isfinite(d->qpos[2]))
      throw std::runtime_error("MuJoCo's state became non-finite at t " + std::to_string(d->time));
  }
  r.phase_ends.push_back(error_at(d.get(), rows.back()));
  r.final = r.phase_ends.back();
  return r;
}

std::string describe(const Replay& r) {
  const double deg = 180.0 / M_PI;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "final Δθ %+.3f°, Δxy %.4f; largest Δθ %+.3f° (t %.2f), Δxy %.4f (t %.2f); "
                "largest contact force %.0f",
                r.final.dtheta * deg, r.final.dxy, r.largest_dtheta.dtheta * deg,
                r.largest_dtheta.t, r.largest_dxy.dxy, r.largest_dxy.t, r.largest_contact_force);
  return buf;
}

}  // namespace fingergait::mujoco_test
