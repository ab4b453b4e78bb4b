// Private to sim. RAII owners for the SUNDIALS 6 objects the integrator uses, the one flag-checking
// helper, and OdeIntegrator, a small CVODE wrapper for y' = f(t, y) with root functions.
//
// Ownership. Each class owns exactly one C object, frees it in its destructor and is
// move-only. Free order matters: the CVODE memory, then the linear solver, the matrix and the
// vectors, and the SUNContext last; OdeIntegrator declares its members in that order.
//
// SUNDIALS 6 API (SUNContext_Create takes a void* communicator; 7 changes it to SUNComm).
//
// Errors. Every SUNDIALS return code passes through check_flag(); a constructor whose C call
// returns NULL throws CvodeError naming the call. CvodeError is the one exception of this
// file that the simulator turns into a run failure (FailureKind::solver, exit 3); a bad
// argument (std::invalid_argument) is a caller's bug. Destructors never throw: the codes
// of the free functions are ignored there (they can only fail on a NULL argument).
#pragma once

#include <cvode/cvode.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "fingergait/sim/model.h"

namespace fingergait::sim {

// A failure of SUNDIALS itself: a negative return code, a NULL from a constructor, or a
// right-hand side or root function that returned a non-finite value.
class CvodeError : public std::runtime_error {
 public:
  explicit CvodeError(const std::string& what) : std::runtime_error(what) {}
};

// Returns flag when flag >= 0 (CV_SUCCESS, CV_TSTOP_RETURN, CV_ROOT_RETURN, ...). Throws
// CvodeError "<call> failed with flag <flag> (<NAME>)" when flag < 0, NAME from
// CVodeGetReturnFlagName for calls whose name starts with "CVode" and omitted otherwise
// (other SUNDIALS packages number their codes differently).
int check_flag(int flag, const char* call);

// SUNContext_Create / SUNContext_Free. Every other SUNDIALS object is created in one.
class SunContext {
 public:
  SunContext();
  SUNContext get() const { return ctx_.get(); }

 private:
  struct Free {
    void operator()(SUNContext ctx) const;
  };
  std::unique_ptr<std::remove_pointer_t<SUNContext>, Free> ctx_;
};

// N_VNew_Serial / N_VDestroy: a serial vector of `length` doubles, zero-initialised.
class NVector {
 public:
  NVector(sunindextype length, SUNContext ctx);
  N_Vector get() const { return v_.get(); }
  std::size_t size() const;
  std::span<double> values();
  std::span<const double> values() const;

 private:
  struct Free {
    void operator()(N_Vector v) const;
  };
  std::unique_ptr<std::remove_pointer_t<N_Vector>, Free> v_;
};

// SUNDenseMatrix / SUNMatDestroy: a rows x cols dense matrix.
class DenseMatrix {
 public:
  DenseMatrix(sunindextype rows, sunindextype cols, SUNContext ctx);
  SUNMatrix get() const { return m_.get(); }

 private:
  struct Free {
    void operator()(SUNMatrix m) const;
  };
  std::unique_ptr<std::remove_pointer_t<SUNMatrix>, Free> m_;
};

// SUNLinSol_Dense / SUNLinSolFree: a dense LU solver for systems shaped like (A, y).
class DenseLinearSolver {
 public:
  DenseLinearSolver(N_Vector y, SUNMatrix A, SUNContext ctx);
  SUNLinearSolver get() const { return ls_.get(); }

 private:
  struct Free {
    void operator()(SUNLinearSolver ls) const;
  };
  std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, Free> ls_;
};

// CVodeCreate / CVodeFree. lmm is CV_BDF or CV_ADAMS.
class CvodeMemory {
 public:
  CvodeMemory(int lmm, SUNContext ctx);
  void* get() const { return mem_.get(); }

 private:
  struct Free {
    void operator()(void* mem) const;
  };
  std::unique_ptr<void, Free> mem_;
};

// --- OdeIntegrator -------------------------------------------------------------------------

// y' = f(t, y): writes ydot (same size as y). Throwing aborts the integration; the exception
// reaches the caller of step()/advance() unchanged.
using OdeRhs = std::function<void(double t, std::span<const double> y, std::span<double> ydot)>;
// g(t, y): writes the root function values g (one per root function). CVODE stops where a
// component changes sign.
using OdeRootFn = std::function<void(double t, std::span<const double> y, std::span<double> g)>;

enum class StepStatus { success, stop_time, root };

struct StepResult {
  double t = 0.0;  // the time the solution y() refers to
  StepStatus status = StepStatus::success;
};

// CVODE on a serial vector, BDF or Adams, Newton iterations with the dense direct solver
// (difference-quotient Jacobian), scalar tolerances. CVODE's messages are captured and
// appended to the exceptions instead of printed. Rejects non-finite y0, tolerances and times
// (std::invalid_argument). A right-hand side or root function that returns a non-finite
// value stops the integration with CvodeError "... is not finite at t = <t>"; what f or g
// throws reaches the caller unchanged.
// Movable (the CVODE user data points into a heap block that moves with it); a moved-from
// integrator may only be destroyed or assigned to.
class OdeIntegrator {
 public:
  // `settings` are the scenario's (model.h: IntegratorSettings): the method (both use Newton
  // iterations with the dense solver), CVodeSStolerances' rtol and atol (error weight
  // 1 / (rtol |y_i| + atol)), CVodeSetMaxNumSteps per call of step()/advance() (max_steps),
  // CVodeSetMinStep / CVodeSetMaxStep (0: none), CVodeSetMaxErrTestFails,
  // CVodeSetMaxConvFails and CVodeSetMaxNonlinIters. stop_time: CVodeSetStopTime if finite.
  OdeIntegrator(OdeRhs f, double t0, std::span<const double> y0,
                const IntegratorSettings& settings = {},
                double stop_time = std::numeric_limits<double>::infinity());
  ~OdeIntegrator();
  OdeIntegrator(OdeIntegrator&&) noexcept;
  OdeIntegrator& operator=(OdeIntegrator&&) noexcept;

  // CVodeRootInit with `count` functions (count = 0 removes them).
  void set_roots(int count, OdeRootFn g);
  // CVodeSetStopTime: no step passes t_stop.
  void set_stop_time(double t_stop);
  // CV_ONE_STEP: one internal step towards t_out (it may pass t_out), or up to a root.
  StepResult step(double t_out);
  // CV_NORMAL: the solution interpolated at t_out, or at an earlier root or stop time.
  StepResult advance(double t_out);
  // CVodeReInit: restart at (t0, y0), same size, keeping options and root functions.
  void reinit(double t0, std::span<const double> y0);

  // The solution at the time of the last returned StepResult (t0 before any step).
  std::span<const double> y() const;
  double t() const;
  // CVodeGetDky(k = 0): the interpolant at t within the last step.
  std::vector<double> interpolate(double t) const;
  // CVodeGetRootInfo after StepStatus::root: per function, +1 rising, -1 falling, 0 none.
  std::vector<int> roots_found() const;
  long num_steps() const;  // CVodeGetNumSteps
  // CVodeGetNumRhsEvals plus CVodeGetNumLinRhsEvals (the difference-quotient Jacobian's).
  long num_rhs_evals() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  StepResult run(double t_out, int task);
};

}  // namespace fingergait::sim
