#include "sundials.h"

#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <sstream>
#include <stdexcept>
#include <string>

#include "fingergait/core/error.h"

namespace fingergait::sim {

namespace {

template <class T>
T* check_ptr(T* p, const char* call) {
  if (p == nullptr) throw CvodeError(std::string(call) + " returned NULL");
  return p;
}

bool all_finite(std::span<const double> v) {
  for (const double x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

}  // namespace

int check_flag(int flag, const char* call) {
  if (flag >= 0) return flag;
  std::ostringstream msg;
  msg << call << " failed with flag " << flag;
  // CVodeGetReturnFlagName returns a malloc'ed string the caller frees.
  if (std::strncmp(call, "CVode", 5) == 0) {
    if (char* name = CVodeGetReturnFlagName(flag)) {
      msg << " (" << name << ")";
      std::free(name);
    }
  }
  throw CvodeError(msg.str());
}

// --- RAII owners ---------------------------------------------------------------------------

SunContext::SunContext() {
  SUNContext ctx = nullptr;
  check_flag(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
  ctx_.reset(check_ptr(ctx, "SUNContext_Create"));
}

void SunContext::Free::operator()(SUNContext ctx) const { SUNContext_Free(&ctx); }

NVector::NVector(sunindextype length, SUNContext ctx)
    : v_(check_ptr(N_VNew_Serial(length, ctx), "N_VNew_Serial")) {
  N_VConst(0.0, v_.get());
  FINGERGAIT_DEMAND(N_VGetArrayPointer(v_.get()) != nullptr && N_VGetLength(v_.get()) == length);
}

void NVector::Free::operator()(N_Vector v) const { N_VDestroy(v); }

std::size_t NVector::size() const { return static_cast<std::size_t>(N_VGetLength(v_.get())); }

std::span<double> NVector::values() { return {N_VGetArrayPointer(v_.get()), size()}; }

std::span<const double> NVector::values() const { return {N_VGetArrayPointer(v_.get()), size()}; }

DenseMatrix::DenseMatrix(sunindextype rows, sunindextype cols, SUNContext ctx)
    : m_(check_ptr(SUNDenseMatrix(rows, cols, ctx), "SUNDenseMatrix")) {}

void DenseMatrix::Free::operator()(SUNMatrix m) const { SUNMatDestroy(m); }

DenseLinearSolver::DenseLinearSolver(N_Vector y, SUNMatrix A, SUNContext ctx)
    : ls_(check_ptr(SUNLinSol_Dense(y, A, ctx), "SUNLinSol_Dense")) {}

void DenseLinearSolver::Free::operator()(SUNLinearSolver ls) const { SUNLinSolFree(ls); }

CvodeMemory::CvodeMemory(int lmm, SUNContext ctx)
    : mem_(check_ptr(CVodeCreate(lmm, ctx), "CVodeCreate")) {}

void CvodeMemory::Free::operator()(void* mem) const { CVodeFree(&mem); }

// --- OdeIntegrator -------------------------------------------------------------------------

// Members in construction order; destruction runs backwards, CVODE memory first.
struct OdeIntegrator::Impl {
  OdeRhs f;
  OdeRootFn g;
  int n_roots = 0;
  SunContext ctx;
  NVector y;
  DenseMatrix A;
  DenseLinearSolver ls;
  CvodeMemory mem;
  double t = 0.0;
  std::exception_ptr pending;  // thrown by f or g, or their non-finite output, inside CVODE
  std::string last_message;    // CVODE's last error or warning message

  Impl(OdeRhs rhs, sunindextype n, int lmm)
      : f(std::move(rhs)),
        y(n, ctx.get()),
        A(n, n, ctx.get()),
        ls(y.get(), A.get(), ctx.get()),
        mem(lmm, ctx.get()) {}

  // Calls a user function for CVODE: no exception crosses into C, and a non-finite state
  // (CVODE's own steps diverged: with an atol far below the state's scale its error weights
  // overflow) or output is refused; each leaves the reason in `pending` and returns −1
  // (unrecoverable).
  template <class Fn>
  int guarded(const char* what, double at, Fn&& call, std::span<const double> in,
              std::span<const double> out) {
    if (!all_finite(in)) {
      std::ostringstream msg;
      msg.precision(17);
      msg << "the integrator's state is not finite at t = " << at
          << " (its steps diverged: is integrator.atol far too small?)";
      pending = std::make_exception_ptr(CvodeError(msg.str()));
      return -1;
    }
    try {
      call();
    } catch (...) {
      pending = std::current_exception();
      return -1;
    }
    if (!all_finite(out)) {
      std::ostringstream msg;
      msg.precision(17);
      msg << what << " is not finite at t = " << at;
      pending = std::make_exception_ptr(CvodeError(msg.str()));
      return -1;
    }
    return 0;
  }

  // The C callbacks.
  static int rhs(double t, N_Vector y, N_Vector ydot, void* data) {
    auto* self = static_cast<Impl*>(data);
    const auto n = static_cast<std::size_t>(N_VGetLength(y));
    FINGERGAIT_ASSERT(N_VGetLength(ydot) == N_VGetLength(y));
    const std::span<double> out(N_VGetArrayPointer(ydot), n);
    const std::span<const double> in(N_VGetArrayPointer(y), n);
    return self->guarded(
        "right-hand side", t, [&] { self->f(t, in, out); }, in, out);
  }

  static int roots(double t, N_Vector y, double* gout, void* data) {
    auto* self = static_cast<Impl*>(data);
    const auto n = static_cast<std::size_t>(N_VGetLength(y));
    const std::span<double> out(gout, static_cast<std::size_t>(self->n_roots));
    const std::span<const double> in(N_VGetArrayPointer(y), n);
    return self->guarded(
        "root function", t, [&] { self->g(t, in, out); }, in, out);
  }

  static void error_handler(int, const char* module, const char* function, char* msg, void* data) {
    static_cast<Impl*>(data)->last_message = std::string(module) + "::" + function + ": " + msg;
  }

  // check_flag plus the pending callback exception and CVODE's own message.
  int check(int flag, const char* call) {
    if (flag >= 0) return flag;
    if (pending) {
      std::exception_ptr e = pending;
      pending = nullptr;
      std::rethrow_exception(e);
    }
    try {
      check_flag(flag, call);
    } catch (const CvodeError& e) {
      double t_cur = t;
      CVodeGetCurrentTime(mem.get(), &t_cur);
      std::ostringstream msg;
      msg.precision(17);
      msg << e.what() << " at t = " << t_cur;
      if (!last_message.empty()) msg << ": " << last_message;
      throw CvodeError(msg.str());
    }
    return flag;
  }
};

OdeIntegrator::OdeIntegrator(OdeRhs f, double t0, std::span<const double> y0,
                             const IntegratorSettings& options, double stop_time) {
  // Validate the problem and the options.
  if (y0.empty()) throw std::invalid_argument("OdeIntegrator: empty state");
  if (!std::isfinite(t0) || !all_finite(y0)) {
    throw std::invalid_argument("OdeIntegrator: non-finite t0 or y0");
  }
  if (!(options.rtol > 0.0) || !(options.atol > 0.0) || !std::isfinite(options.rtol) ||
      !std::isfinite(options.atol) || options.max_steps <= 0 || std::isnan(stop_time)) {
    throw std::invalid_argument(
        "OdeIntegrator: rtol and atol must be positive and finite, "
        "max_steps positive");
  }
  if (!(options.min_step >= 0.0) || !(options.max_step >= 0.0) ||
      !std::isfinite(options.min_step) || !std::isfinite(options.max_step) ||
      (options.max_step > 0.0 && options.min_step > options.max_step) ||
      options.max_error_test_failures < 1 || options.max_convergence_failures < 1 ||
      options.max_nonlinear_iterations < 1) {
    throw std::invalid_argument(
        "OdeIntegrator: min_step and max_step must be finite and "
        "0 <= min_step <= max_step (0: none), the failure and iteration "
        "limits at least 1");
  }
  if (!f) throw std::invalid_argument("OdeIntegrator: no right-hand side");

  // Create the SUNDIALS objects and copy y0 in.
  const int lmm = options.method == IntegratorSettings::Method::bdf ? CV_BDF : CV_ADAMS;
  impl_ = std::make_unique<Impl>(std::move(f), static_cast<sunindextype>(y0.size()), lmm);
  Impl& d = *impl_;
  std::copy(y0.begin(), y0.end(), d.y.values().begin());
  d.t = t0;

  // Configure CVODE.
  void* mem = d.mem.get();
  d.check(CVodeSetErrHandlerFn(mem, &Impl::error_handler, &d), "CVodeSetErrHandlerFn");
  d.check(CVodeInit(mem, &Impl::rhs, t0, d.y.get()), "CVodeInit");
  d.check(CVodeSetUserData(mem, &d), "CVodeSetUserData");
  d.check(CVodeSStolerances(mem, options.rtol, options.atol), "CVodeSStolerances");
  d.check(CVodeSetMaxNumSteps(mem, options.max_steps), "CVodeSetMaxNumSteps");
  if (options.min_step > 0.0) d.check(CVodeSetMinStep(mem, options.min_step), "CVodeSetMinStep");
  if (options.max_step > 0.0) d.check(CVodeSetMaxStep(mem, options.max_step), "CVodeSetMaxStep");
  d.check(CVodeSetMaxErrTestFails(mem, options.max_error_test_failures), "CVodeSetMaxErrTestFails");
  d.check(CVodeSetMaxConvFails(mem, options.max_convergence_failures), "CVodeSetMaxConvFails");
  d.check(CVodeSetMaxNonlinIters(mem, options.max_nonlinear_iterations), "CVodeSetMaxNonlinIters");
  d.check(CVodeSetLinearSolver(mem, d.ls.get(), d.A.get()), "CVodeSetLinearSolver");
  if (std::isfinite(stop_time)) set_stop_time(stop_time);
}

OdeIntegrator::~OdeIntegrator() = default;
OdeIntegrator::OdeIntegrator(OdeIntegrator&&) noexcept = default;
OdeIntegrator& OdeIntegrator::operator=(OdeIntegrator&&) noexcept = default;

void OdeIntegrator::set_roots(int count, OdeRootFn g) {
  if (count < 0 || (count > 0 && !g)) {
    throw std::invalid_argument("OdeIntegrator::set_roots: bad count or empty function");
  }
  impl_->g = std::move(g);
  impl_->n_roots = count;
  impl_->check(CVodeRootInit(impl_->mem.get(), count, count > 0 ? &Impl::roots : nullptr),
               "CVodeRootInit");
}

void OdeIntegrator::set_stop_time(double t_stop) {
  if (!std::isfinite(t_stop)) throw std::invalid_argument("OdeIntegrator: non-finite t_stop");
  impl_->check(CVodeSetStopTime(impl_->mem.get(), t_stop), "CVodeSetStopTime");
}

StepResult OdeIntegrator::run(double t_out, int task) {
  if (!std::isfinite(t_out)) throw std::invalid_argument("OdeIntegrator: non-finite t_out");
  Impl& d = *impl_;
  double t_ret = d.t;
  const int flag = d.check(CVode(d.mem.get(), t_out, d.y.get(), &t_ret, task), "CVode");
  d.t = t_ret;
  StepResult result{t_ret, StepStatus::success};
  if (flag == CV_ROOT_RETURN) result.status = StepStatus::root;
  if (flag == CV_TSTOP_RETURN) result.status = StepStatus::stop_time;
  return result;
}

StepResult OdeIntegrator::step(double t_out) { return run(t_out, CV_ONE_STEP); }

StepResult OdeIntegrator::advance(double t_out) { return run(t_out, CV_NORMAL); }

void OdeIntegrator::reinit(double t0, std::span<const double> y0) {
  Impl& d = *impl_;
  if (y0.size() != d.y.size() || !std::isfinite(t0) || !all_finite(y0)) {
    throw std::invalid_argument("OdeIntegrator::reinit: wrong size or non-finite state");
  }
  std::copy(y0.begin(), y0.end(), d.y.values().begin());
  d.t = t0;
  d.check(CVodeReInit(d.mem.get(), t0, d.y.get()), "CVodeReInit");
}

std::span<const double> OdeIntegrator::y() const { return impl_->y.values(); }

double OdeIntegrator::t() const { return impl_->t; }

std::vector<double> OdeIntegrator::interpolate(double t) const {
  Impl& d = *impl_;
  NVector out(static_cast<sunindextype>(d.y.size()), d.ctx.get());
  d.check(CVodeGetDky(d.mem.get(), t, 0, out.get()), "CVodeGetDky");
  return {out.values().begin(), out.values().end()};
}

std::vector<int> OdeIntegrator::roots_found() const {
  std::vector<int> info(static_cast<std::size_t>(impl_->n_roots), 0);
  if (!info.empty())
    impl_->check(CVodeGetRootInfo(impl_->mem.get(), info.data()), "CVodeGetRootInfo");
  return info;
}

long OdeIntegrator::num_steps() const {
  long n = 0;
  impl_->check(CVodeGetNumSteps(impl_->mem.get(), &n), "CVodeGetNumSteps");
  return n;
}

long OdeIntegrator::num_rhs_evals() const {
  long n = 0;
  long n_jac = 0;
  impl_->check(CVodeGetNumRhsEvals(impl_->mem.get(), &n), "CVodeGetNumRhsEvals");
  impl_->check(CVodeGetNumLinRhsEvals(impl_->mem.get(), &n_jac), "CVodeGetNumLinRhsEvals");
  return n + n_jac;
}

}  // namespace fingergait::sim
