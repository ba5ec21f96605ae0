/* plant.c: RK4 of the generated forward dynamics, in double (see plant.h).
 *
 * generated/puma560/puma560_fd.c is compiled here, inside this translation
 * unit, rather than linked from the puma560_model target (15 MB of C):
 *   - casadi_real is forced to double, whatever the controller build uses;
 *   - CASADI_SYMBOL_EXPORT is 'static', so puma560_fd and its companions are
 *     private to this file, and CasADi's internal helpers get the prefix
 *     CODEGEN_PREFIX (CasADi tests CASADI_CODEGEN_PREFIX, uses CODEGEN_PREFIX):
 *     nothing clashes with the generated symbols of the controller library.
 * The step is the one of the Python simulator (runtime/c/nnosc_sim.c).
 */
#undef casadi_real
#define casadi_real double
#undef casadi_int
#define casadi_int long long int
#define CASADI_SYMBOL_EXPORT static
#define CASADI_CODEGEN_PREFIX
#define CODEGEN_PREFIX embedded_loop_plant_fd_

#if defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wunused-function"
#endif

#include "puma560_fd.c"

#include "plant.h"

#include <math.h>

#define N PLANT_NQ

static int rhs(const double *q, const double *qd, const double *tau, double *qdd) {
  const double *arg[8];
  double *res[8];
  long long iw[8];
  double w[512];
  casadi_int sz_arg, sz_res, sz_iw, sz_w;
  puma560_fd_work(&sz_arg, &sz_res, &sz_iw, &sz_w);
  if (sz_arg > 8 || sz_res > 8 || sz_iw > 8 || sz_w > 512) return 1;
  arg[0] = q; arg[1] = qd; arg[2] = tau;
  res[0] = qdd;
  return puma560_fd(arg, res, iw, w, 0) != 0;
}

/* One RK4 step of (q, qd) with tau held. */
static int rk4_step(double *q, double *qd, const double *tau, double h) {
  double k1[N], k2[N], k3[N], k4[N], qa[N], va[N], v1[N], v2[N], v3[N];
  int i, err = 0;
  err |= rhs(q, qd, tau, k1);
  for (i = 0; i < N; ++i) { qa[i] = q[i] + 0.5 * h * qd[i]; va[i] = qd[i] + 0.5 * h * k1[i]; v1[i] = va[i]; }
  err |= rhs(qa, va, tau, k2);
  for (i = 0; i < N; ++i) { qa[i] = q[i] + 0.5 * h * v1[i]; va[i] = qd[i] + 0.5 * h * k2[i]; v2[i] = va[i]; }
  err |= rhs(qa, va, tau, k3);
  for (i = 0; i < N; ++i) { qa[i] = q[i] + h * v2[i]; va[i] = qd[i] + h * k3[i]; v3[i] = va[i]; }
  err |= rhs(qa, va, tau, k4);
  for (i = 0; i < N; ++i) {
    q[i] += h / 6.0 * (qd[i] + 2.0 * v1[i] + 2.0 * v2[i] + v3[i]);
    qd[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
  return err;
}

int plant_rk4(double *q, double *qd, const double *tau, double dt, int n) {
  int j, i;
  for (j = 0; j < n; ++j)
    if (rk4_step(q, qd, tau, dt)) return 1;
  for (i = 0; i < N; ++i)
    if (!isfinite(q[i]) || !isfinite(qd[i])) return 2;
  return 0;
}
