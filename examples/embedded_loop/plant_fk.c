/* plant_fk.c: the generated forward kinematics in double (see plant.h and
 * plant.c for why the generated source is included here, its symbols private). */
#undef casadi_real
#define casadi_real double
#undef casadi_int
#define casadi_int long long int
#define CASADI_SYMBOL_EXPORT static
#define CASADI_CODEGEN_PREFIX
#define CODEGEN_PREFIX embedded_loop_plant_fk_

#if defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wunused-function"
#endif

#include "puma560_fk.c"

#include "plant.h"

int plant_fk(const double *q, double *x) {
  const double *arg[8];
  double *res[8];
  long long iw[8];
  double w[512];
  casadi_int sz_arg, sz_res, sz_iw, sz_w;
  puma560_fk_work(&sz_arg, &sz_res, &sz_iw, &sz_w);
  if (sz_arg > 8 || sz_res > 8 || sz_iw > 8 || sz_w > 512) return 1;
  arg[0] = q;
  res[0] = x;
  return puma560_fk(arg, res, iw, w, 0) != 0;
}
