// fingergait_mujoco_frames: the MuJoCo peer of `fingergait render RUN --only frames` (issue 26,
// bench/README.md). MuJoCo 2.2's own renderer draws the frames of a run from its MuJoCo export
// (`fingergait export RUN --mujoco DIR`: model.xml) and its trajectory.csv, offscreen through
// OSMesa (llvmpipe, 4x MSAA), and writes them as RGB PNGs with the options fingergait uses
// (zlib level 1, no row filter).
//
//   fingergait_mujoco_frames MODEL.xml TRAJECTORY.csv OUTDIR [--frames 40] [--size 960x720]
//
// Frame k of N (k = 0 … N − 1) shows the last trajectory row at or before
// t_first + (t_last − t_first) k / (N − 1): qpos from the row (the model's joints object_x,
// object_y, object_theta and finger<i>_q<j> are the columns x, y, theta and q<i>_<j>), the
// fingers out of contact (contact<i> = 0) greyed, MuJoCo's contact points with their friction
// sector edges, and a caption. The free camera looks straight down, fitted to the extents of
// every geom over the whole trajectory. Rendering runs on the main thread; a second thread
// encodes and writes the PNG of the frame before (fingergait's export uses both cores too).
// LP_NUM_THREADS is 0 (llvmpipe rasterises in the calling thread) unless set.
//
// Exit status: 0 done, 2 bad input (arguments, model, trajectory, output directory), 3 the
// environment (OSMesa, OpenGL, writing a file).
#include <dlfcn.h>
#include <mujoco/mujoco.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct EnvironmentError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Options {
  std::string model, trajectory, outdir;
  int frames = 40, width = 960, height = 720;
};

int parse_int(const std::string& s, const std::string& what) {
  std::size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || v < 1)
    throw InputError(what + " must be a positive integer, got '" + s + "'");
  return v;
}

Options parse_args(int argc, char** argv) {
  Options o;
  std::vector<std::string> pos;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" || a == "--size") {
      if (i + 1 >= argc) throw InputError(a + " needs a value");
      const std::string v = argv[++i];
      if (a == "--frames") {
        o.frames = parse_int(v, "--frames");
      } else {
        const auto x = v.find('x');
        if (x == std::string::npos)
          throw InputError("--size must be WIDTHxHEIGHT, got '" + v + "'");
        o.width = parse_int(v.substr(0, x), "--size's width");
        o.height = parse_int(v.substr(x + 1), "--size's height");
      }
    } else if (a.rfind("--", 0) == 0) {
      throw InputError("unknown option " + a);
    } else {
      pos.push_back(a);
    }
  }
  if (pos.size() != 3)
    throw InputError(
        "usage: fingergait_mujoco_frames MODEL.xml TRAJECTORY.csv OUTDIR "
        "[--frames 40] [--size 960x720]");
  o.model = pos[0];
  o.trajectory = pos[1];
  o.outdir = pos[2];
  return o;
}

// trajectory.csv: the numeric columns asked for, row by row, and the kind column.
struct Trajectory {
  std::vector<std::vector<double>> rows;  // rows[r][c], c indexing the columns asked for
  std::vector<std::string> kinds;         // roll, gait, slide; empty without the column
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

Trajectory read_trajectory(const std::string& path, const std::vector<std::string>& wanted) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot open trajectory '" + path + "'");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty file");
  const std::vector<std::string> header = split(line);
  Trajectory tr;
  std::vector<int> index;
  for (const std::string& w : wanted) {
    const auto it = std::find(header.begin(), header.end(), w);
    if (it == header.end()) throw InputError(path + ": no column '" + w + "'");
    index.push_back(static_cast<int>(it - header.begin()));
  }
  const auto kind_it = std::find(header.begin(), header.end(), "kind");
  const int kind = kind_it == header.end() ? -1 : static_cast<int>(kind_it - header.begin());
  for (int r = 2; std::getline(in, line); ++r) {
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line);
    if (f.size() != header.size())
      throw InputError(path + ":" + std::to_string(r) + ": " + std::to_string(f.size()) +
                       " fields, the header has " + std::to_string(header.size()));
    std::vector<double> row;
    for (std::size_t c = 0; c < index.size(); ++c) {
      const std::string& s = f[static_cast<std::size_t>(index[c])];
      char* end = nullptr;
      const double v = std::strtod(s.c_str(), &end);
      if (s.empty() || *end != '\0' || !std::isfinite(v))
        throw InputError(path + ":" + std::to_string(r) + ": column '" + wanted[c] +
                         "' is not a finite number: '" + s + "'");
      row.push_back(v);
    }
    if (!tr.rows.empty() && row[0] < tr.rows.back()[0])
      throw InputError(path + ":" + std::to_string(r) + ": time goes back");
    tr.rows.push_back(std::move(row));
    tr.kinds.push_back(kind >= 0 ? f[static_cast<std::size_t>(kind)] : "");
  }
  if (tr.rows.empty()) throw InputError(path + ": no rows");
  return tr;
}

// The trajectory column of a model joint: object_x → x, finger2_q3 → q2_3.
std::string column_of_joint(const std::string& joint) {
  if (joint == "object_x") return "x";
  if (joint == "object_y") return "y";
  if (joint == "object_theta") return "theta";
  int i = 0, j = 0;
  char tail = 0;
  if (std::sscanf(joint.c_str(), "finger%d_q%d%c", &i, &j, &tail) == 2)
    return "q" + std::to_string(i) + "_" + std::to_string(j);
  throw InputError("model joint '" + joint + "' is not one of fingergait's export");
}

// OSMesa, opened at run time as fingergait does (render/src/osmesa_abi.h).
class OsMesa {
 public:
  OsMesa(int width, int height) : buffer_(4 * static_cast<std::size_t>(width) * height) {
    lib_ = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_GLOBAL);
    if (lib_ == nullptr)
      throw EnvironmentError(std::string("cannot open libOSMesa.so.8: ") + dlerror());
    using Create = void* (*)(unsigned, int, int, int, void*);
    using Make = unsigned char (*)(void*, void*, unsigned, int, int);
    auto create = reinterpret_cast<Create>(dlsym(lib_, "OSMesaCreateContextExt"));
    auto make = reinterpret_cast<Make>(dlsym(lib_, "OSMesaMakeCurrent"));
    destroy_ = reinterpret_cast<void (*)(void*)>(dlsym(lib_, "OSMesaDestroyContext"));
    if (create == nullptr || make == nullptr || destroy_ == nullptr)
      throw EnvironmentError("libOSMesa.so.8 lacks OSMesaCreateContextExt/MakeCurrent");
    ctx_ = create(0x1908 /* GL_RGBA */, 24, 8, 0, nullptr);
    if (ctx_ == nullptr) throw EnvironmentError("OSMesaCreateContextExt failed");
    if (!make(ctx_, buffer_.data(), 0x1401 /* GL_UNSIGNED_BYTE */, width, height))
      throw EnvironmentError("OSMesaMakeCurrent failed");
  }
  ~OsMesa() {
    if (ctx_ != nullptr) destroy_(ctx_);
  }
  OsMesa(const OsMesa&) = delete;
  OsMesa& operator=(const OsMesa&) = delete;

 private:
  void* lib_ = nullptr;
  void* ctx_ = nullptr;
  void (*destroy_)(void*) = nullptr;
  std::vector<unsigned char> buffer_;
};

// An RGB image bottom row first (glReadPixels' order) written top row first: the flip is
// the order of the row pointers. Level 1, no filter: fingergait's PngOptions for frames.
void write_png(const std::string& path, const std::vector<unsigned char>& rgb, int width,
               int height) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) throw EnvironmentError("cannot create " + path + ": " + std::strerror(errno));
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y)
    rows[static_cast<std::size_t>(y)] =
        const_cast<png_bytep>(rgb.data() + 3 * static_cast<std::size_t>(width) * (height - 1 - y));
  bool ok = info != nullptr;
  if (ok && setjmp(png_jmpbuf(png)) == 0) {
    png_init_io(png, f);
    png_set_compression_level(png, 1);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
    png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    png_write_image(png, rows.data());
    png_write_end(png, nullptr);
  } else {
    ok = false;
  }
  png_destroy_write_struct(&png, &info);
  if (std::fclose(f) != 0 || !ok) throw EnvironmentError("writing " + path + " failed");
}

// One writer thread: the frame before is encoded while this one renders.
class PngWriter {
 public:
  PngWriter(int width, int height)
      : width_(width),
        height_(height),
        rgb_(3 * static_cast<std::size_t>(width) * height),
        thread_([this] { run(); }) {}
  ~PngWriter() {
    {
      const std::lock_guard lock(mutex_);
      done_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  PngWriter(const PngWriter&) = delete;
  PngWriter& operator=(const PngWriter&) = delete;

  // Hands over `rgb` (swapped with the buffer the writer has finished with).
  void submit(std::string path, std::vector<unsigned char>& rgb) {
    std::unique_lock lock(mutex_);
    cv_.wait(lock, [this] { return !pending_; });
    if (!error_.empty()) throw EnvironmentError(error_);
    path_ = std::move(path);
    rgb.swap(rgb_);
    pending_ = true;
    cv_.notify_all();
  }
  void finish() {
    std::unique_lock lock(mutex_);
    cv_.wait(lock, [this] { return !pending_; });
    if (!error_.empty()) throw EnvironmentError(error_);
  }

 private:
  void run() {
    std::unique_lock lock(mutex_);
    while (true) {
      cv_.wait(lock, [this] { return pending_ || done_; });
      if (!pending_) return;
      lock.unlock();
      std::string error;
      try {
        write_png(path_, rgb_, width_, height_);
      } catch (const std::exception& e) {
        error = e.what();
      }
      lock.lock();
      if (!error.empty() && error_.empty()) error_ = error;
      pending_ = false;
      cv_.notify_all();
    }
  }

  int width_, height_;
  std::vector<unsigned char> rgb_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool pending_ = false, done_ = false;
  std::string path_, error_;
  std::thread thread_;
};

struct Bounds {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY, z1 = -INFINITY;
  void add(double x, double y, double z) {
    z1 = std::max(z1, z);
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
};

// Every geom's extent in the plane at the current kinematics: spheres by their radius,
// boxes by their corners, meshes by their vertices, anything else by its bounding sphere.
void add_geoms(const mjModel* m, const mjData* d, Bounds& b) {
  for (int g = 0; g < m->ngeom; ++g) {
    const mjtNum* p = d->geom_xpos + 3 * g;
    const mjtNum* R = d->geom_xmat + 9 * g;
    const auto add_local = [&](double x, double y, double z) {
      b.add(p[0] + R[0] * x + R[1] * y + R[2] * z, p[1] + R[3] * x + R[4] * y + R[5] * z,
            p[2] + R[6] * x + R[7] * y + R[8] * z);
    };
    const mjtNum* s = m->geom_size + 3 * g;
    switch (m->geom_type[g]) {
      case mjGEOM_BOX:
        for (int c = 0; c < 8; ++c)
          add_local((c & 1 ? 1 : -1) * s[0], (c & 2 ? 1 : -1) * s[1], (c & 4 ? 1 : -1) * s[2]);
        break;
      case mjGEOM_MESH: {
        const int mesh = m->geom_dataid[g];
        const float* v = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
        for (int k = 0; k < m->mesh_vertnum[mesh]; ++k)
          add_local(v[3 * k], v[3 * k + 1], v[3 * k + 2]);
        break;
      }
      default: {
        const double r = m->geom_type[g] == mjGEOM_SPHERE ? s[0] : m->geom_rbound[g];
        b.add(p[0] - r, p[1] - r, p[2] + r);
        b.add(p[0] + r, p[1] + r, p[2] + r);
      }
    }
  }
}

// Each of MuJoCo's contacts (mj_forward's collisions of the export's pairs) as fingergait draws
// a contact: the two edges n ± μt of its friction sector from the contact point into the
// larger of its geoms (the object), 0.25 of that geom's bounding radius long, as 2-pixel red
// lines just above every geom (z_top), so that the top-down camera sees them.
void add_friction_sectors(const mjModel* m, const mjData* d, double z_top, mjvScene& scn) {
  const float red[4] = {0.80f, 0.08f, 0.08f, 1.0f};
  for (int c = 0; c < d->ncon && scn.ngeom + 2 <= scn.maxgeom; ++c) {
    const mjContact& con = d->contact[c];
    // The frame's normal points from geom1 to geom2 (MuJoCo orders a pair's geoms by type).
    const double r1 = m->geom_rbound[con.geom1], r2 = m->geom_rbound[con.geom2];
    const double into = r2 >= r1 ? 1.0 : -1.0;
    const double nx = into * con.frame[0], ny = into * con.frame[1];
    const double mu = con.friction[0], len = 0.25 * std::max(r1, r2);
    for (const double sign : {1.0, -1.0}) {
      double ex = nx - sign * mu * ny, ey = ny + sign * mu * nx;  // n ± μ t, t = n turned +90°
      const double norm = std::hypot(ex, ey);
      ex *= len / norm;
      ey *= len / norm;
      mjvGeom* g = scn.geoms + scn.ngeom++;
      mjv_initGeom(g, mjGEOM_LINE, nullptr, nullptr, nullptr, red);
      mjv_makeConnector(g, mjGEOM_LINE, 2.0, con.pos[0], con.pos[1], z_top, con.pos[0] + ex,
                        con.pos[1] + ey, z_top);
    }
  }
}

int run(const Options& o) {
  // llvmpipe's own rasteriser threads: off unless the user chose (as the fingergait CLI).
  setenv("LP_NUM_THREADS", "0", 0);

  char error[1000] = "";
  mjModel* m = mj_loadXML(o.model.c_str(), nullptr, error, sizeof error);
  if (m == nullptr) throw InputError("cannot load model '" + o.model + "': " + error);
  mjData* d = mj_makeData(m);

  // The trajectory columns of the model's joints, and of each finger's contact flag.
  std::vector<std::string> wanted = {"t", "phase"};
  std::vector<int> qpos_adr;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_SLIDE && m->jnt_type[j] != mjJNT_HINGE)
      throw InputError("model joint " + std::to_string(j) + " is neither slide nor hinge");
    wanted.push_back(column_of_joint(mj_id2name(m, mjOBJ_JOINT, j)));
    qpos_adr.push_back(m->jnt_qposadr[j]);
  }
  // Each geom's finger (1-based; 0 for the object), from the names finger<i>_….
  std::vector<int> geom_finger(static_cast<std::size_t>(m->ngeom), 0);
  int fingers = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    int i = 0;
    if (name != nullptr && std::sscanf(name, "finger%d_", &i) == 1 && i >= 1) {
      geom_finger[static_cast<std::size_t>(g)] = i;
      fingers = std::max(fingers, i);
    }
  }
  const std::size_t contact0 = wanted.size();
  for (int i = 1; i <= fingers; ++i) wanted.push_back("contact" + std::to_string(i));
  const Trajectory tr = read_trajectory(o.trajectory, wanted);

  std::error_code ec;
  std::filesystem::create_directories(o.outdir, ec);
  if (!std::filesystem::is_directory(o.outdir))
    throw InputError("cannot create output directory '" + o.outdir + "'");

  const auto set_row = [&](std::size_t r) {
    for (std::size_t j = 0; j < qpos_adr.size(); ++j) d->qpos[qpos_adr[j]] = tr.rows[r][2 + j];
  };

  // The camera's fit: every geom over every row, as fit_view does with the scene's bodies.
  Bounds b;
  for (std::size_t r = 0; r < tr.rows.size(); ++r) {
    set_row(r);
    mj_kinematics(m, d);
    add_geoms(m, d, b);
  }

  const OsMesa gl(o.width, o.height);
  m->vis.global.offwidth = o.width;
  m->vis.global.offheight = o.height;
  m->vis.quality.offsamples = 4;  // 4x MSAA, as fingergait's renderer
  // The export has no light but the headlight, which casts no shadow: no 4096² shadow map
  // (0.2 s of mjr_makeContext on llvmpipe) for nothing.
  m->vis.quality.shadowsize = 0;
  mjvScene scn;
  mjvCamera cam;
  mjvOption opt;
  mjrContext con;
  mjv_defaultScene(&scn);
  mjv_defaultCamera(&cam);
  mjv_defaultOption(&opt);
  mjr_defaultContext(&con);
  mjv_makeScene(m, &scn, 1000);
  mjr_makeContext(m, &con, mjFONTSCALE_150);
  if (con.offWidth != o.width || con.offHeight != o.height)
    throw EnvironmentError("MuJoCo's offscreen buffer is " + std::to_string(con.offWidth) + "x" +
                           std::to_string(con.offHeight));
  mjr_setBuffer(mjFB_OFFSCREEN, &con);
  opt.flags[mjVIS_CONTACTPOINT] = 1;

  // Top-down, x to the right and y up, the bounds plus a 6 % margin filling the frame.
  const double margin = 0.06 * std::max(b.x1 - b.x0, b.y1 - b.y0);
  const double half_h = 0.5 * (b.y1 - b.y0) + margin;
  const double half_w = 0.5 * (b.x1 - b.x0) + margin;
  const double aspect = static_cast<double>(o.width) / o.height;
  const double tan_half = std::tan(0.5 * m->vis.global.fovy * mjPI / 180.0);
  cam.type = mjCAMERA_FREE;
  cam.lookat[0] = 0.5 * (b.x0 + b.x1);
  cam.lookat[1] = 0.5 * (b.y0 + b.y1);
  cam.lookat[2] = 0.0;
  cam.elevation = -90.0;
  cam.azimuth = 90.0;
  cam.distance = std::max(half_h, half_w / aspect) / tan_half + b.z1;

  // The original colours, and grey for a lifted finger.
  std::vector<float> rgba(m->geom_rgba, m->geom_rgba + 4 * m->ngeom);
  const float grey[4] = {0.62f, 0.62f, 0.64f, 1.0f};

  const mjrRect viewport = {0, 0, o.width, o.height};
  std::vector<unsigned char> rgb(3 * static_cast<std::size_t>(o.width) * o.height);
  PngWriter writer(o.width, o.height);
  const double t_first = tr.rows.front()[0], t_last = tr.rows.back()[0];
  std::size_t r = 0;
  for (int k = 0; k < o.frames; ++k) {
    const double t = o.frames == 1 ? t_first : t_first + (t_last - t_first) * k / (o.frames - 1);
    while (r + 1 < tr.rows.size() && tr.rows[r + 1][0] <= t) ++r;
    if (k > 0 && k == o.frames - 1) r = tr.rows.size() - 1;
    set_row(r);
    for (int g = 0; g < m->ngeom; ++g) {
      const int i = geom_finger[static_cast<std::size_t>(g)];
      const bool lifted = i > 0 && tr.rows[r][contact0 + static_cast<std::size_t>(i - 1)] == 0.0;
      std::copy_n(lifted ? grey : &rgba[4 * static_cast<std::size_t>(g)], 4, m->geom_rgba + 4 * g);
    }
    mj_forward(m, d);
    mjv_updateScene(m, d, &opt, nullptr, &cam, mjCAT_ALL, &scn);
    add_friction_sectors(m, d, b.z1, scn);
    mjr_render(viewport, &scn, &con);
    char caption[160];
    std::snprintf(caption, sizeof caption, "frame %d  t = %.3f  phase %d (%s)", k + 1,
                  tr.rows[r][0], static_cast<int>(tr.rows[r][1]), tr.kinds[r].c_str());
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, caption, nullptr, &con);
    mjr_readPixels(rgb.data(), nullptr, viewport, &con);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", k + 1);
    writer.submit((std::filesystem::path(o.outdir) / name).string(), rgb);
  }
  writer.finish();
  std::printf("wrote %d frames %s/frame_0001.png … frame_%04d.png (%dx%d)\n", o.frames,
              o.outdir.c_str(), o.frames, o.width, o.height);

  mjr_freeContext(&con);
  mjv_freeScene(&scn);
  mj_deleteData(d);
  mj_deleteModel(m);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse_args(argc, argv));
  } catch (const InputError& e) {
    std::fprintf(stderr, "fingergait_mujoco_frames: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fingergait_mujoco_frames: %s\n", e.what());
    return 3;
  }
}
