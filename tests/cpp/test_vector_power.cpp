// SPDX-License-Identifier: GPL-2.0-only
// icecspm: standalone unit tests of vector_power.h (f^n = exp(n ln f) with our own ln and exp,
// the artificial-stress factor of pair cspm/solid), against std::log, std::exp and std::pow.
// No LAMMPS, no test framework. Build and run:
//   g++ -std=c++17 -O2 -Wall -Wextra -I lammps_plugin/src tests/cpp/test_vector_power.cpp -o t && ./t
// The last line of the output is "N passed, N failed"; the exit code is non-zero on failure.

#include "check.h"
#include "vector_power.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <random>
#include <vector>

using namespace icecspm;
using icecspm_test::check_summary;

// CHECK and check_summary: tests/cpp/check.h

static const double kUlp = std::ldexp(1.0, -52);

// ln f to 2 ulp of |ln f| (absolute 2 ulp of ln 2 near f = 1, where ln f -> 0, relative there)
static void test_log()
{
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> exponent(-307.0, 307.0);
  double worst = 0.0;
  for (int k = 0; k < 200000; k++) {
    const double f = std::pow(10.0, exponent(rng));
    const double got = log_of_normal(f), want = std::log(f);
    const double err = std::fabs(got - want) / std::fmax(std::fabs(want), 1e-300);
    worst = std::fmax(worst, err);
  }
  CHECK(worst <= 2.0 * kUlp, "ln over 1e-307..1e307: worst relative error %.3g ulp", worst / kUlp);
  // near 1 (cancellation in e ln2 + ln m does not occur: e = 0 there)
  std::uniform_real_distribution<double> near_one(0.7, 1.42);
  worst = 0.0;
  for (int k = 0; k < 200000; k++) {
    const double f = near_one(rng);
    const double want = std::log(f);
    if (want == 0.0) continue;
    worst = std::fmax(worst, std::fabs(log_of_normal(f) - want) / std::fabs(want));
  }
  CHECK(worst <= 2.0 * kUlp, "ln near 1: worst relative error %.3g ulp", worst / kUlp);
  CHECK(log_of_normal(1.0) == 0.0, "ln 1 = %.17g", log_of_normal(1.0));
  CHECK(log_of_normal(2.0) == std::log(2.0), "ln 2 = %.17g", log_of_normal(2.0));
}

static void test_exp()
{
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> argument(-708.0, 709.0);
  double worst = 0.0;
  for (int k = 0; k < 200000; k++) {
    const double y = argument(rng);
    const double want = std::exp(y);
    worst = std::fmax(worst, std::fabs(exp_in_range(y) - want) / want);
  }
  CHECK(worst <= 2.0 * kUlp, "exp over [-708, 709]: worst relative error %.3g ulp", worst / kUlp);
  std::uniform_real_distribution<double> small(-1.0, 1.0);
  worst = 0.0;
  for (int k = 0; k < 200000; k++) {
    const double y = small(rng);
    worst = std::fmax(worst, std::fabs(exp_in_range(y) - std::exp(y)) / std::exp(y));
  }
  CHECK(worst <= 2.0 * kUlp, "exp over [-1, 1]: worst relative error %.3g ulp", worst / kUlp);
  CHECK(exp_in_range(0.0) == 1.0, "exp 0 = %.17g", exp_in_range(0.0));
}

// f^n against std::pow: relative error within (3 + 2 |n ln f|) ulp; exact at f = 1 and 0
static void test_power()
{
  const double exponents[] = {0.5, 1.0, 2.0, 2.55, 3.7, 4.0, 8.0};
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> decades(-300.0, 3.0);
  std::uniform_real_distribution<double> kernel_range(0.0, 3.0);    // f = W(r)/W(dx) in practice
  for (double n : exponents) {
    double worst = 0.0, worst_near_one = 0.0;
    for (int k = 0; k < 100000; k++) {
      const double f = std::pow(10.0, decades(rng));
      const double want = std::pow(f, n);
      if (!(want >= 3.4e-308) || want > 8.0e307) continue;    // inside the unsaturated range
      const double y = std::fabs(n * std::log(f));
      const double err = std::fabs(power_of_nonnegative(f, n) - want) / want / ((3.0 + 2.0 * y) * kUlp);
      worst = std::fmax(worst, err);
      const double g = kernel_range(rng);
      if (g == 0.0) continue;
      const double want_g = std::pow(g, n);
      const double y_g = std::fabs(n * std::log(g));
      worst_near_one = std::fmax(worst_near_one, std::fabs(power_of_nonnegative(g, n) - want_g) / want_g /
                                                     ((3.0 + 2.0 * y_g) * kUlp));
    }
    CHECK(worst <= 1.0, "n = %g: worst error %.3g of the bound (3 + 2|n ln f|) ulp", n, worst);
    CHECK(worst_near_one <= 1.0, "n = %g, f in (0, 3): worst error %.3g of the bound", n, worst_near_one);
    CHECK(power_of_nonnegative(1.0, n) == 1.0, "1^%g = %.17g", n, power_of_nonnegative(1.0, n));
    CHECK(power_of_nonnegative(0.0, n) == 0.0, "0^%g = %.17g", n, power_of_nonnegative(0.0, n));
    CHECK(power_of_nonnegative(1e-310, n) == 0.0, "subnormal^%g = %.17g", n, power_of_nonnegative(1e-310, n));
  }
  // saturation: f^n below exp(-708) stays at most about that, above exp(709) about that
  const double tiny = power_of_nonnegative(1e-200, 4.0);
  CHECK(tiny > 0.0 && tiny <= 3.4e-308, "(1e-200)^4 saturates: %.17g", tiny);
  const double huge = power_of_nonnegative(1e100, 8.0);
  CHECK(huge >= 8.0e307 && std::isfinite(huge), "(1e100)^8 saturates: %.17g", huge);
}

// the vectorised run gives the scalar function's values exactly, at every position of the run
static void test_run()
{
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> w(0.0, 2.0);
  for (int count : {0, 1, 3, 7, 8, 31, 32, 33, 64, 101, 1000}) {
    std::vector<double> base(count), out(count, -1.0);
    for (auto &b : base) b = w(rng);
    if (count > 2) base[1] = 0.0;
    const double scale = 1.3, n = 2.55;
    scaled_powers(count, base.data(), scale, n, out.data());
    int mismatches = 0;
    for (int k = 0; k < count; k++)
      if (out[k] != power_of_nonnegative(scale * base[k], n)) mismatches++;
    CHECK(mismatches == 0, "run of %d: %d values differ from the scalar function", count, mismatches);
  }
}

int main()
{
  test_log();
  test_exp();
  test_power();
  test_run();
  return check_summary();
}
