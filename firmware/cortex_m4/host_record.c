/* Host, double build: run the NN controller closed loop against the
 * generated plant puma560_fd and write the controller's inputs as a C header
 * of float arrays (the recorded data the float replays consume).
 *
 *   plant: RK4, PUMA560_TASK_PLANT_SUBSTEPS substeps per period h, torque
 *          held over the period; q(0) = PUMA560_TASK_Q0 at rest;
 *   encoder: q_m = res * floor(q / res + 0.5), res = enc_res (0: exact);
 *   reference: the circle of runtime/trajectory.py, x_d = c + r (cos th,
 *          sin th) on axes PUMA560_TASK_AXIS_A/B, th from a quintic ramp of
 *          the angular rate, xd_d and xdd_d analytic.
 *
 * usage: host_record STEPS OUT.h
 * Build: cc -std=c99 -O2 -I<build> -I<generated> host_record.c puma560_nn_ctrl.c
 *        puma560_nn_signals.c puma560_fk.c puma560_ctrl_util.c puma560_fd.c -lm
 * (<build> holds puma560_params.h from `nnosc export-params`). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "puma560_ctrl.h"
#include "puma560_params.h"

#define NQ PUMA560_NQ
#define NREF PUMA560_NREF

static const double Q0[NQ] = PUMA560_TASK_Q0;
static const double CENTER[NQ] = PUMA560_TASK_CENTER;
static const double PI = 3.14159265358979323846;

/* The circle reference at time t (runtime/trajectory.py). */
static void circle(double t, double *ref) {
  const double w = 2 * PI / PUMA560_TASK_PERIOD, Tr = PUMA560_TASK_RAMP_TIME, r = PUMA560_TASK_RADIUS;
  const int a = PUMA560_TASK_AXIS_A, b = PUMA560_TASK_AXIS_B;
  double u = t / Tr, th, thd, thdd, c, s;
  int i;
  if (u < 0) u = 0;
  if (u > 1) u = 1;
  if (t <= Tr)
    th = w * Tr * (2.5 * pow(u, 4) - 3 * pow(u, 5) + pow(u, 6));
  else
    th = w * Tr * 0.5 + w * (t - Tr);
  thd = w * (10 * pow(u, 3) - 15 * pow(u, 4) + 6 * pow(u, 5));
  thdd = t <= Tr ? w * (30 * u * u - 60 * pow(u, 3) + 30 * pow(u, 4)) / Tr : 0.0;
  for (i = 0; i < NREF; ++i) ref[i] = 0;
  for (i = 0; i < NQ; ++i) ref[i] = CENTER[i];
  c = cos(th);
  s = sin(th);
  ref[a] += r * c;
  ref[b] += r * s;
  ref[6 + a] = -r * s * thd;
  ref[6 + b] = r * c * thd;
  ref[12 + a] = -r * s * thdd - r * c * thd * thd;
  ref[12 + b] = r * c * thdd - r * s * thd * thd;
}

/* (qd, qdd) of the state (q, qd) under torque tau. */
static void deriv(const double *q, const double *qd, const double *tau, double *dq, double *dqd) {
  static double w[PUMA560_FD_SZ_W];
  casadi_int iw[1];
  const double *arg[PUMA560_FD_SZ_ARG];
  double *res[PUMA560_FD_SZ_RES];
  int i;
  arg[0] = q;
  arg[1] = qd;
  arg[2] = tau;
  res[0] = dqd;
  if (puma560_fd(arg, res, iw, w, 0)) {
    fprintf(stderr, "puma560_fd failed\n");
    exit(1);
  }
  for (i = 0; i < NQ; ++i) dq[i] = qd[i];
}

static void rk4(double *q, double *qd, const double *tau, double dt) {
  double k1q[NQ], k1v[NQ], k2q[NQ], k2v[NQ], k3q[NQ], k3v[NQ], k4q[NQ], k4v[NQ], tq[NQ], tv[NQ];
  int i;
  deriv(q, qd, tau, k1q, k1v);
  for (i = 0; i < NQ; ++i) tq[i] = q[i] + 0.5 * dt * k1q[i], tv[i] = qd[i] + 0.5 * dt * k1v[i];
  deriv(tq, tv, tau, k2q, k2v);
  for (i = 0; i < NQ; ++i) tq[i] = q[i] + 0.5 * dt * k2q[i], tv[i] = qd[i] + 0.5 * dt * k2v[i];
  deriv(tq, tv, tau, k3q, k3v);
  for (i = 0; i < NQ; ++i) tq[i] = q[i] + dt * k3q[i], tv[i] = qd[i] + dt * k3v[i];
  deriv(tq, tv, tau, k4q, k4v);
  for (i = 0; i < NQ; ++i) {
    q[i] += dt / 6 * (k1q[i] + 2 * k2q[i] + 2 * k3q[i] + k4q[i]);
    qd[i] += dt / 6 * (k1v[i] + 2 * k2v[i] + 2 * k3v[i] + k4v[i]);
  }
}

static void encoder(const double *q, const double *res, double *q_m) {
  int i;
  for (i = 0; i < NQ; ++i) q_m[i] = res[i] > 0 ? res[i] * floor(q[i] / res[i] + 0.5) : q[i];
}

/* Values as float literals that read back exactly ("%.9e" round-trips a float). */
static void put_row(FILE *f, const double *v, int n) {
  int i;
  fputs("  {", f);
  for (i = 0; i < n; ++i) fprintf(f, "%s%.9ef", i ? ", " : "", (double)(float)v[i]);
  fputs("},\n", f);
}

static puma560_nn_ctx ctx;

int main(int argc, char **argv) {
  const puma560_nn_params *p = &PUMA560_NN_PARAMS;
  const int sub = PUMA560_TASK_PLANT_SUBSTEPS;
  double q[NQ], qd[NQ] = {0}, q_m[NQ], (*qm_log)[NQ], (*ref_log)[NREF], (*tau_log)[NQ];
  double tau[NQ], max_err = 0;
  long k, K;
  int i, st;
  FILE *f;

  if (argc != 3 || (K = atol(argv[1])) < 1) {
    fprintf(stderr, "usage: %s STEPS OUT.h\n", argv[0]);
    return 2;
  }
  qm_log = malloc(sizeof *qm_log * K);
  ref_log = malloc(sizeof *ref_log * K);
  tau_log = malloc(sizeof *tau_log * K);
  if (!qm_log || !ref_log || !tau_log) return 1;
  for (i = 0; i < NQ; ++i) q[i] = Q0[i];
  encoder(q, p->enc_res, q_m);
  /* The float replays start from init at the float rounding of this reading. */
  if ((st = puma560_nn_init(&ctx, p, q_m)) != PUMA560_OK) {
    fprintf(stderr, "init: status %d\n", st);
    return 1;
  }
  for (k = 0; k < K; ++k) {
    encoder(q, p->enc_res, q_m);
    circle(k * p->h, ref_log[k]);
    for (i = 0; i < NQ; ++i) qm_log[k][i] = q_m[i];
    if ((st = puma560_nn_step(&ctx, q_m, ref_log[k], tau)) != PUMA560_OK) {
      fprintf(stderr, "step %ld: status %d\n", k, st);
      return 1;
    }
    for (i = 0; i < NQ; ++i) tau_log[k][i] = tau[i];
    for (i = 0; i < sub; ++i) rk4(q, qd, tau, p->h / sub);
  }
  for (i = 0; i < 3; ++i) {
    double e = fabs(ctx.x[i] - ref_log[K - 1][i]);
    if (e > max_err) max_err = e;
  }

  if (!(f = fopen(argv[2], "w"))) return 1;
  fprintf(f, "/* Recorded inputs of the NN controller, written by firmware/cortex_m4/host_record.c:\n"
             " * %ld steps from reset of a closed-loop double run against puma560_fd (RK4, %d\n"
             " * substeps), encoder-quantized q_m, the task circle as reference.\n"
             " * Largest position error |x - x_d| at the last step: %.3e m. */\n",
          K, sub, max_err);
  fprintf(f, "#define REC_STEPS %ld\n", K);
  fprintf(f, "static const float REC_QM0[1][%d] = {\n", NQ);
  encoder(Q0, p->enc_res, q_m);
  put_row(f, q_m, NQ);
  fprintf(f, "};\nstatic const float REC_QM[%ld][%d] = {\n", K, NQ);
  for (k = 0; k < K; ++k) put_row(f, qm_log[k], NQ);
  fprintf(f, "};\nstatic const float REC_REF[%ld][%d] = {\n", K, NREF);
  for (k = 0; k < K; ++k) put_row(f, ref_log[k], NREF);
  fprintf(f, "};\n#ifdef REC_WITH_DOUBLE_TAU\n/* Torques of the double run [N m] (for comparison on the host only). */\n"
             "static const double REC_TAU_DOUBLE[%ld][%d] = {\n", K, NQ);
  for (k = 0; k < K; ++k) {
    fputs("  {", f);
    for (i = 0; i < NQ; ++i) fprintf(f, "%s%.17g", i ? ", " : "", tau_log[k][i]);
    fputs("},\n", f);
  }
  fputs("};\n#endif\n", f);
  fclose(f);
  printf("recorded %ld steps, last position error %.3e m\n", K, max_err);
  return 0;
}
