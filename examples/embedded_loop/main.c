/* main.c: the neuro-adaptive operational-space controller of the PUMA 560,
 * as firmware would run it, at 1 kHz against a simulated arm.
 *
 * Build and run (from the repository root; CMake >= 3.13, a C99 compiler):
 *   cmake -S examples/embedded_loop -B build/embedded_loop -DCMAKE_BUILD_TYPE=Release
 *   cmake --build build/embedded_loop -j
 *   build/embedded_loop/embedded_loop [LOG]
 * Add -DPUMA560_FLOAT=ON to the first command for a float controller (the
 * plant stays double). The parameters come from puma560_params.h beside this
 * file, written by
 *   nnosc export-params --out examples/embedded_loop/puma560_params.h
 *
 * The loop is the one of `nnosc simulate --controller nn` (runtime/sim.py):
 * per period h = params.h, at t_k = k h, k = 0 .. steps-1,
 * steps = round((RAMP_TIME + PERIODS PERIOD) / h):
 *   q_m = enc_res * floor(q / enc_res + 1/2)   (encoder)
 *   tau = puma560_nn_step(ctx, q_m, ref(t_k))  (clipped to +-tau_max)
 *   q, qd <- PLANT_SUBSTEPS RK4 steps of the forward dynamics, tau held.
 * The arm starts at rest at PUMA560_TASK_Q0; the controller is initialised
 * with the quantized q0. The reference is the circle of
 * runtime/trajectory.py. Printed: one line
 *   peak_error_mm x=<> y=<> z=<>
 * the largest |x_d - x| over the last two periods (x = fk of the true q at
 * t_k, t_k >= t_last - 2 PERIOD), as in runtime/experiment.py `metrics`;
 * then an informational line (steps, casadi_real, saturated steps).
 * On a controller or plant failure: a line on stderr with the step's status
 * (puma560_status) and exit status 1.
 *
 * LOG (optional argument): a binary file of the controller's inputs and
 * outputs, one record per step k = 0 .. steps-1, no header, each record 30
 * doubles (IEEE 754 binary64, the machine's byte order, little-endian on
 * x86-64 and ARM):
 *   q_m[6]  [rad]   encoder reading passed to step (as double)
 *   ref[18]         (x_d, xd_d, xdd_d) passed to step (as double)
 *   tau[6]  [N m]   torque step returned (as double)
 * In a float build, q_m, ref and tau are the float values the controller saw
 * and returned, widened to double. Records stop at a failed step (that step
 * is not written).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "plant.h"
#include "puma560_params.h"

#define NQ PUMA560_NQ
#define NREF PUMA560_NREF
#define LOG_WIDTH (NQ + NREF + NQ)
#define PI 3.14159265358979323846 /* np.pi, as a double */

/* runtime/trajectory.py `circle`: reference (x_d, xd_d, xdd_d) at time t. */
static void circle(double t, const double *center, double radius, double period, double ramp_time, int a,
                   int b, double *out) {
  const double w = 2.0 * PI / period, T_r = ramp_time;
  double u = t / T_r, S, dS, th, thd, thdd, c, s;
  int i;
  if (u < 0.0) u = 0.0;
  if (u > 1.0) u = 1.0;
  S = 10 * pow(u, 3) - 15 * pow(u, 4) + 6 * pow(u, 5);
  dS = (30 * pow(u, 2) - 60 * pow(u, 3) + 30 * pow(u, 4)) / T_r;
  th = t <= T_r ? w * T_r * (2.5 * pow(u, 4) - 3 * pow(u, 5) + pow(u, 6)) : w * T_r * 0.5 + w * (t - T_r);
  thd = w * S;
  thdd = t <= T_r ? w * dS : 0.0;
  for (i = 0; i < NREF; ++i) out[i] = i < 6 ? center[i] : 0.0;
  c = cos(th);
  s = sin(th);
  out[a] += radius * c;
  out[b] += radius * s;
  out[6 + a] = -radius * s * thd;
  out[6 + b] = radius * c * thd;
  out[12 + a] = -radius * s * thdd - radius * c * thd * thd;
  out[12 + b] = radius * c * thdd - radius * s * thd * thd;
}

static double quantize(double v, double res) {
  return res > 0.0 ? res * floor(v / res + 0.5) : v;
}

int main(int argc, char **argv) {
  static puma560_nn_ctx ctx; /* about 25 kB: static, not on the stack */
  const puma560_nn_params *p = &PUMA560_NN_PARAMS;
  const double q0[NQ] = PUMA560_TASK_Q0, center[6] = PUMA560_TASK_CENTER;
  const double h = (double)p->h, period = PUMA560_TASK_PERIOD;
  const int n_sub = PUMA560_TASK_PLANT_SUBSTEPS;
  const long steps = lround((PUMA560_TASK_RAMP_TIME + PUMA560_TASK_PERIODS * PUMA560_TASK_PERIOD) / h);
  const double t_from = (steps - 1) * h - 2 * period + 1e-9; /* metrics: the last two periods */
  double q[NQ], qd[NQ], x[6], ref_d[NREF], tau_d[NQ], peak[3] = {0, 0, 0}, rec[LOG_WIDTH];
  casadi_real q_m[NQ], ref[NREF], tau[NQ];
  long k, saturated = 0;
  int i, status;
  FILE *log = NULL;

  if (argc > 2) {
    fprintf(stderr, "usage: %s [LOG]\n", argv[0]);
    return 2;
  }
  if (argc == 2 && !(log = fopen(argv[1], "wb"))) {
    perror(argv[1]);
    return 2;
  }
  for (i = 0; i < NQ; ++i) {
    q[i] = q0[i];
    qd[i] = 0.0;
    q_m[i] = (casadi_real)quantize(q[i], (double)p->enc_res[i]);
  }
  status = puma560_nn_init(&ctx, p, q_m);
  if (status != PUMA560_OK) {
    fprintf(stderr, "puma560_nn_init: status %d\n", status);
    return 1;
  }
  for (k = 0; k < steps; ++k) {
    const double t = k * h;
    int err;
    for (i = 0; i < NQ; ++i) q_m[i] = (casadi_real)quantize(q[i], (double)p->enc_res[i]);
    circle(t, center, PUMA560_TASK_RADIUS, period, PUMA560_TASK_RAMP_TIME, PUMA560_TASK_AXIS_A,
           PUMA560_TASK_AXIS_B, ref_d);
    for (i = 0; i < NREF; ++i) ref[i] = (casadi_real)ref_d[i];
    if (t >= t_from) {
      if (plant_fk(q, x)) {
        fprintf(stderr, "plant_fk failed at step %ld\n", k);
        return 1;
      }
      for (i = 0; i < 3; ++i) {
        double e = fabs(ref_d[i] - x[i]) * 1e3;
        if (e > peak[i]) peak[i] = e;
      }
    }
    status = puma560_nn_step(&ctx, q_m, ref, tau);
    if (status != PUMA560_OK) {
      fprintf(stderr, "puma560_nn_step: status %d at step %ld (t = %.3f s)\n", status, k, t);
      if (log) fclose(log);
      return 1;
    }
    if (ctx.saturated) ++saturated;
    for (i = 0; i < NQ; ++i) tau_d[i] = (double)tau[i];
    if (log) {
      for (i = 0; i < NQ; ++i) rec[i] = (double)q_m[i];
      for (i = 0; i < NREF; ++i) rec[NQ + i] = (double)ref[i];
      for (i = 0; i < NQ; ++i) rec[NQ + NREF + i] = tau_d[i];
      if (fwrite(rec, sizeof rec[0], LOG_WIDTH, log) != LOG_WIDTH) {
        perror(argv[1]);
        return 2;
      }
    }
    err = plant_rk4(q, qd, tau_d, h / n_sub, n_sub);
    if (err) {
      fprintf(stderr, "plant: %s at step %ld (t = %.3f s)\n", err == 1 ? "fd failed" : "state not finite", k, t);
      if (log) fclose(log);
      return 1;
    }
  }
  if (log && fclose(log) != 0) {
    perror(argv[1]);
    return 2;
  }
  printf("peak_error_mm x=%.9g y=%.9g z=%.9g\n", peak[0], peak[1], peak[2]);
  printf("steps=%ld casadi_real=%s saturated_steps=%ld\n", steps, sizeof(casadi_real) == sizeof(float) ? "float" : "double",
         saturated);
  return 0;
}
