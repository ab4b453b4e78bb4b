// Tests the SUNDIALS RAII owners, check_flag and OdeIntegrator against closed-form ODEs.
#include "sundials.h"  // private to sim (sim/src)

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace fingergait::sim {
namespace {

// y' = -y.
void decay(double, std::span<const double> y, std::span<double> ydot) { ydot[0] = -y[0]; }

// x'' = -x as (x, v)' = (v, -x).
void oscillator(double, std::span<const double> y, std::span<double> ydot) {
  ydot[0] = y[1];
  ydot[1] = -y[0];
}

TEST(Sundials, OwnersCreateAndMove) {
  SunContext ctx;
  ASSERT_NE(ctx.get(), nullptr);
  NVector v(3, ctx.get());
  ASSERT_EQ(v.size(), 3u);
  for (const double x : v.values()) EXPECT_EQ(x, 0.0);
  v.values()[1] = 2.5;
  NVector moved = std::move(v);
  EXPECT_EQ(moved.values()[1], 2.5);
  DenseMatrix A(3, 3, ctx.get());
  DenseLinearSolver ls(moved.get(), A.get(), ctx.get());
  CvodeMemory mem(CV_BDF, ctx.get());
  EXPECT_NE(A.get(), nullptr);
  EXPECT_NE(ls.get(), nullptr);
  EXPECT_NE(mem.get(), nullptr);
}

TEST(Sundials, CheckFlag) {
  EXPECT_EQ(check_flag(CV_SUCCESS, "CVode"), CV_SUCCESS);
  EXPECT_EQ(check_flag(CV_ROOT_RETURN, "CVode"), CV_ROOT_RETURN);
  try {
    check_flag(CV_TOO_MUCH_WORK, "CVode");
    FAIL() << "no exception";
  } catch (const CvodeError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("CVode failed with flag -1"), std::string::npos) << what;
    EXPECT_NE(what.find("CV_TOO_MUCH_WORK"), std::string::npos) << what;
  }
  EXPECT_THROW(check_flag(-801, "SUNLinSolSetup"), CvodeError);
}

// BDF and Adams on y' = -y at rtol 1e-8. CVODE controls the local error, so the global
// error is a modest multiple of rtol |y| + atol: observed 1.7e-7 (BDF) and 3.9e-8 (Adams)
// relative over five time constants; the bound 50 x the tolerance leaves margin.
TEST(OdeIntegrator, ExponentialDecay) {
  for (const auto method :
       {sim::IntegratorSettings::Method::bdf, sim::IntegratorSettings::Method::adams}) {
    sim::IntegratorSettings options;
    options.method = method;
    options.rtol = 1e-8;
    options.atol = 1e-12;
    const std::vector<double> y0{1.0};
    OdeIntegrator ode(decay, 0.0, y0, options);
    double worst = 0.0;
    for (int k = 1; k <= 5; ++k) {
      const StepResult r = ode.advance(k);
      ASSERT_EQ(r.status, StepStatus::success);
      ASSERT_EQ(r.t, k);
      const double exact = std::exp(-r.t);
      worst = std::max(worst, std::abs(ode.y()[0] - exact) / exact);
      EXPECT_NEAR(ode.y()[0], exact, 50 * (options.rtol * exact + options.atol));
    }
    std::printf("decay (%s): worst relative error %.3g, %ld steps, %ld rhs evals\n",
                method == sim::IntegratorSettings::Method::bdf ? "BDF" : "Adams", worst,
                ode.num_steps(), ode.num_rhs_evals());
  }
}

// The harmonic oscillator over about three periods, and its error shrinking with rtol
// (BDF: Adams' global error at 1e-6 happens to be below 1e-8's tenfold).
TEST(OdeIntegrator, HarmonicOscillator) {
  const double t_end = 20.0;
  double previous_error = std::numeric_limits<double>::infinity();
  for (const double rtol : {1e-6, 1e-8, 1e-10}) {
    sim::IntegratorSettings options;
    options.method = sim::IntegratorSettings::Method::bdf;
    options.rtol = rtol;
    options.atol = rtol * 1e-2;
    const std::vector<double> y0{1.0, 0.0};
    OdeIntegrator ode(oscillator, 0.0, y0, options);
    ode.advance(t_end);
    const double error = std::hypot(ode.y()[0] - std::cos(t_end), ode.y()[1] + std::sin(t_end));
    std::printf("oscillator rtol %.0e: error %.3g, %ld steps\n", rtol, error, ode.num_steps());
    EXPECT_LT(error, 200 * rtol);
    EXPECT_LT(error, previous_error / 10);
    previous_error = error;
  }
}

// One-step mode: each call takes one internal step; the count matches CVODE's, times
// increase strictly, and the stop time is hit exactly.
TEST(OdeIntegrator, OneStepModeCountsSteps) {
  const double t_end = 3.0;
  sim::IntegratorSettings options;
  options.rtol = 1e-9;
  options.atol = 1e-12;
  const std::vector<double> y0{1.0, 0.0};
  OdeIntegrator ode(oscillator, 0.0, y0, options, t_end);
  long calls = 0;
  double t_prev = 0.0;
  StepResult r;
  do {
    r = ode.step(t_end);
    ++calls;
    ASSERT_GT(r.t, t_prev);
    ASSERT_LE(r.t, t_end);
    // Within a step the interpolant agrees with the step's end point.
    const std::vector<double> y_end = ode.interpolate(r.t);
    ASSERT_EQ(y_end[0], ode.y()[0]);
    t_prev = r.t;
  } while (r.status != StepStatus::stop_time);
  EXPECT_EQ(r.t, t_end);
  EXPECT_EQ(calls, ode.num_steps());
  EXPECT_GT(calls, 20);
  EXPECT_NEAR(ode.y()[0], std::cos(t_end), 1e-7);
  std::printf("one-step mode: %ld steps to t = %g\n", calls, t_end);
}

// A root function y - 1/2 on y' = -y stops at t = ln 2, falling.
TEST(OdeIntegrator, RootFindsLn2) {
  sim::IntegratorSettings options;
  options.rtol = 1e-12;
  options.atol = 1e-14;
  const std::vector<double> y0{1.0};
  OdeIntegrator ode(decay, 0.0, y0, options);
  ode.set_roots(1,
                [](double, std::span<const double> y, std::span<double> g) { g[0] = y[0] - 0.5; });
  const StepResult r = ode.advance(10.0);
  ASSERT_EQ(r.status, StepStatus::root);
  EXPECT_NEAR(r.t, std::log(2.0), 1e-9);
  EXPECT_NEAR(ode.y()[0], 0.5, 1e-9);
  EXPECT_EQ(ode.roots_found(), std::vector<int>{-1});
  // Continuing past the root reaches t_out.
  const StepResult next = ode.advance(2.0);
  EXPECT_EQ(next.status, StepStatus::success);
  EXPECT_NEAR(ode.y()[0], std::exp(-2.0), 1e-10);
}

TEST(OdeIntegrator, ReinitRestarts) {
  const std::vector<double> y0{1.0};
  OdeIntegrator ode(decay, 0.0, y0, sim::IntegratorSettings{});
  ode.advance(1.0);
  const std::vector<double> y1{2.0};
  ode.reinit(1.0, y1);
  EXPECT_EQ(ode.t(), 1.0);
  ode.advance(2.0);
  EXPECT_NEAR(ode.y()[0], 2.0 * std::exp(-1.0), 1e-6);
}

// An exception in the right-hand side reaches the caller unchanged; a non-finite
// derivative is reported with its time; bad arguments are rejected.
TEST(OdeIntegrator, ErrorsReachTheCaller) {
  const std::vector<double> y0{1.0};
  OdeIntegrator throwing(
      [](double t, std::span<const double> y, std::span<double> ydot) {
        if (t > 0.5) throw std::logic_error("rhs gave up");
        ydot[0] = -y[0];
      },
      0.0, y0);
  EXPECT_THROW(throwing.advance(1.0), std::logic_error);

  OdeIntegrator nan_rhs(
      [](double t, std::span<const double>, std::span<double> ydot) {
        ydot[0] = t > 0.5 ? std::numeric_limits<double>::quiet_NaN() : -1.0;
      },
      0.0, y0);
  try {
    nan_rhs.advance(1.0);
    FAIL() << "no exception";
  } catch (const CvodeError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("not finite"), std::string::npos) << what;
  }

  // A state CVODE's own steps made non-finite never reaches the right-hand side: it is a
  // solver failure (CvodeError), not whatever the function would assert on it.
  OdeIntegrator diverging(
      [](double, std::span<const double> y, std::span<double> ydot) {
        if (!std::isfinite(y[0])) throw std::logic_error("a non-finite state reached the rhs");
        ydot[0] = 1e308;
      },
      0.0, y0);
  try {
    diverging.advance(1e3);
    FAIL() << "no exception";
  } catch (const CvodeError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("the integrator's state is not finite"), std::string::npos) << what;
  }

  const std::vector<double> bad{std::numeric_limits<double>::quiet_NaN()};
  EXPECT_THROW(OdeIntegrator(decay, 0.0, bad), std::invalid_argument);
  sim::IntegratorSettings negative;
  negative.rtol = -1.0;
  EXPECT_THROW(OdeIntegrator(decay, 0.0, y0, negative), std::invalid_argument);
}

}  // namespace
}  // namespace fingergait::sim
