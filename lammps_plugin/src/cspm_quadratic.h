// SPDX-License-Identifier: GPL-2.0-only
// icecspm: second-order (quadratic-consistent) gradient weights (physics.md §2.3, extended).
//
// The first-order CSPM gradient is exact for linear fields only. At a free surface its
// neighbourhood is one-sided, so for a field that varies quadratically (the axial displacement
// of a bent plate, u_x = -kappa x y) it returns the gradient at the centroid of the neighbours,
// about one particle spacing inside the surface: the outer fibres of a thin plate see too
// little strain and the plate is too soft (measured: +23% flexural period at 5 particles
// through the thickness). Fitting a quadratic Taylor polynomial instead,
//   f_j - f_i = h grad f . p + (h^2/2) p^T H p,  p = (x_j - x_i)/h,
// by weighted least squares (weights V_j W_ij) gives gradient weights that are exact for
// quadratic fields:
//   grad f_i = sum_j (f_j - f_i) g_ij,   g_ij = (V_j W_ij / h) R_i q(p_ij),
//   q(p) = (p, p (x) p upper triangle),  R_i = first d rows of M_i^{-1},
//   M_i = sum_j V_j W_ij q(p_ij) q(p_ij)^T     (5x5 in 2D, 9x9 in 3D).
// Where M_i is singular (corners of tiny fragments, isolated particles) the fit falls back to
// the linear one (exact for linear fields), and to zero weights if that is singular too.
// Header-only, no LAMMPS dependency.

#ifndef ICECSPM_CSPM_QUADRATIC_H
#define ICECSPM_CSPM_QUADRATIC_H

#include <cmath>

namespace icecspm {

constexpr int kMaxQuadraticTerms = 9;    // 3D: 3 linear + 6 quadratic

inline int quadratic_terms(int dimension)
{
  return dimension == 2 ? 5 : 9;
}

// q(p): linear terms then the quadratic products (2D: xx, xy, yy; 3D: xx, yy, zz, xy, xz, yz)
inline void quadratic_basis(const double p[3], int dimension, double q[kMaxQuadraticTerms])
{
  q[0] = p[0];
  q[1] = p[1];
  if (dimension == 2) {
    q[2] = p[0] * p[0];
    q[3] = p[0] * p[1];
    q[4] = p[1] * p[1];
    return;
  }
  q[2] = p[2];
  q[3] = p[0] * p[0];
  q[4] = p[1] * p[1];
  q[5] = p[2] * p[2];
  q[6] = p[0] * p[1];
  q[7] = p[0] * p[2];
  q[8] = p[1] * p[2];
}

// Solve M x_k = b_k for the nrhs (<= MAX_RHS) right-hand sides b_k (the rows of B) by
// Gauss-Jordan with partial pivoting; M is n x n (row-major, leading dimension
// kMaxQuadraticTerms) and is not modified. X row k = x_k (for symmetric M: X = B M^{-1}). Returns
// false if a pivot is below tol times the largest diagonal entry; the pivots and that test
// depend on M only, so every set of right-hand sides sees the same decisions. FIXED_N and
// FIXED_RHS > 0 give n and nrhs at compile time (the same operations, unrolled).
template <int MAX_RHS, int FIXED_N = 0, int FIXED_RHS = 0>
inline bool gauss_jordan_rows(const double M[kMaxQuadraticTerms][kMaxQuadraticTerms],
                              const double B[MAX_RHS][kMaxQuadraticTerms], int n_given,
                              int nrhs_given, double tol, double X[MAX_RHS][kMaxQuadraticTerms])
{
  const int n = FIXED_N > 0 ? FIXED_N : n_given;
  const int nrhs = FIXED_RHS > 0 ? FIXED_RHS : nrhs_given;
  double aug[kMaxQuadraticTerms][kMaxQuadraticTerms + MAX_RHS];
  double scale = 0.0;
  for (int a = 0; a < n; a++) {
    for (int b = 0; b < n; b++) aug[a][b] = M[a][b];
    for (int k = 0; k < nrhs; k++) aug[a][n + k] = B[k][a];
    scale = std::fmax(scale, std::fabs(M[a][a]));
  }
  if (!(scale > 0.0)) return false;
  for (int c = 0; c < n; c++) {
    int pivot = c;
    for (int r = c + 1; r < n; r++)
      if (std::fabs(aug[r][c]) > std::fabs(aug[pivot][c])) pivot = r;
    if (!(std::fabs(aug[pivot][c]) > tol * scale)) return false;
    if (pivot != c)
      for (int k = 0; k < n + nrhs; k++) {
        const double t = aug[c][k];
        aug[c][k] = aug[pivot][k];
        aug[pivot][k] = t;
      }
    const double inv = 1.0 / aug[c][c];
    for (int k = c; k < n + nrhs; k++) aug[c][k] *= inv;
    for (int r = 0; r < n; r++) {
      if (r == c || aug[r][c] == 0.0) continue;
      const double factor = aug[r][c];
      for (int k = c; k < n + nrhs; k++) aug[r][k] -= factor * aug[c][k];
    }
  }
  for (int k = 0; k < nrhs; k++)
    for (int a = 0; a < n; a++) X[k][a] = aug[a][n + k];
  return true;
}

// gauss_jordan_rows for up to 3 right-hand sides. Shared by the cspm2 gradient and the
// hourglass control fit.
inline bool solve_rows(const double M[kMaxQuadraticTerms][kMaxQuadraticTerms],
                       const double B[3][kMaxQuadraticTerms], int n, int nrhs, double tol,
                       double X[3][kMaxQuadraticTerms])
{
  return gauss_jordan_rows<3>(M, B, n, nrhs, tol, X);
}

// The first nrhs rows of M^{-1} (M symmetric): solve_rows with the first unit vectors.
inline bool solve_first_rows(const double M[kMaxQuadraticTerms][kMaxQuadraticTerms], int n,
                             int nrhs, double tol, double X[3][kMaxQuadraticTerms])
{
  double unit[3][kMaxQuadraticTerms] = {};
  for (int k = 0; k < nrhs; k++) unit[k][k] = 1.0;
  return solve_rows(M, unit, n, nrhs, tol, X);
}

// Accumulates the moment matrix of one atom and turns it into gradient rows R (d x nterms,
// row-major into rows[]); returns 2 for the quadratic fit, 1 for the linear fallback, 0 if none.
class QuadraticFit {
 public:
  explicit QuadraticFit(int dimension) : dim_(dimension), n_(quadratic_terms(dimension))
  {
    for (int a = 0; a < kMaxQuadraticTerms; a++)
      for (int b = 0; b < kMaxQuadraticTerms; b++) M_[a][b] = 0.0;
  }

  void add(const double p[3], double weight)
  {
    double q[kMaxQuadraticTerms];
    quadratic_basis(p, dim_, q);
    for (int a = 0; a < n_; a++)
      for (int b = a; b < n_; b++) M_[a][b] += weight * q[a] * q[b];
  }

  int rows(double *out) const
  {
    if (dim_ == 2) return rows_in<2>(out);
    return rows_in<3>(out);
  }

  // rows() with the dimension known at compile time
  template <int DIM>
  int rows_in(double *out) const
  {
    constexpr int n = DIM == 2 ? 5 : 9;
    double M[kMaxQuadraticTerms][kMaxQuadraticTerms];
    for (int a = 0; a < n; a++)
      for (int b = 0; b < n; b++) M[a][b] = a <= b ? M_[a][b] : M_[b][a];
    double unit[3][kMaxQuadraticTerms] = {};
    for (int k = 0; k < DIM; k++) unit[k][k] = 1.0;
    double X[3][kMaxQuadraticTerms];
    for (int k = 0; k < DIM * n; k++) out[k] = 0.0;
    constexpr double tol = 1.0e-8;
    // solve_first_rows, unrolled
    if (gauss_jordan_rows<3, n, DIM>(M, unit, n, DIM, tol, X)) {
      for (int k = 0; k < DIM; k++)
        for (int a = 0; a < n; a++) out[k * n + a] = X[k][a];
      return 2;
    }
    // linear fallback: the leading d x d block (linear terms come first in q)
    for (int a = 0; a < n; a++)
      for (int b = 0; b < n; b++) M[a][b] = a <= b ? M_[a][b] : M_[b][a];
    if (gauss_jordan_rows<3, DIM, DIM>(M, unit, DIM, DIM, tol, X)) {
      for (int k = 0; k < DIM; k++)
        for (int a = 0; a < DIM; a++) out[k * n + a] = X[k][a];
      return 1;
    }
    return 0;
  }

 private:
  int dim_;
  int n_;
  double M_[kMaxQuadraticTerms][kMaxQuadraticTerms];
};

// gradient weight vector g = (volume W / h) R q(p), R: d x n rows as produced by QuadraticFit
inline void quadratic_weight(const double *rows, int dimension, const double p[3], double factor,
                             double g[3])
{
  double q[kMaxQuadraticTerms];
  quadratic_basis(p, dimension, q);
  const int n = quadratic_terms(dimension);
  g[0] = g[1] = g[2] = 0.0;
  for (int k = 0; k < dimension; k++) {
    double sum = 0.0;
    for (int a = 0; a < n; a++) sum += rows[k * n + a] * q[a];
    g[k] = factor * sum;
  }
}

}    // namespace icecspm

#endif
