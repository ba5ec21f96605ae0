/* sanitize_driver.c: the three generated controllers in closed loop against
 * the double plant of examples/embedded_loop, then hostile inputs, for the
 * sanitizer and memcheck builds of tests/test_sanitizers.py.
 *
 * Prints one line per check; exits 0 only if every status is the expected
 * one. The memory tools report on their own (and make the exit non-zero). */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "plant.h"
#include "puma560_params.h"

#define N PUMA560_NQ
#define STEPS 3000

static int failures = 0;

static void expect(const char *what, int got, int want) {
  if (got != want) {
    printf("FAIL %s: status %d, expected %d\n", what, got, want);
    ++failures;
  }
}

static void reference(double t, const double *c, double *ref) {
  /* A slow circle in x-y around the centre (enough to move every joint). */
  double w = 2.0 * 3.141592653589793 / PUMA560_TASK_PERIOD, r = 0.02;
  int i;
  for (i = 0; i < 18; ++i) ref[i] = 0.0;
  for (i = 0; i < N; ++i) ref[i] = c[i];
  ref[0] += r * (cos(w * t) - 1.0);
  ref[1] += r * sin(w * t);
  ref[6] = -r * w * sin(w * t);
  ref[7] = r * w * cos(w * t);
  ref[12] = -r * w * w * cos(w * t);
  ref[13] = -r * w * w * sin(w * t);
}

typedef int (*step_fn)(void *, const double *, const double *, double *);
typedef int (*reset_fn)(void *, const double *);

static void closed_loop(const char *name, void *ctx, step_fn step, const double *enc_res, double h) {
  static const double q0[N] = PUMA560_TASK_Q0;
  double q[N], qd[N] = {0}, qm[N], x0[N], ref[18], tau[N];
  int k, i, st;
  memcpy(q, q0, sizeof q);
  plant_fk(q, x0);
  for (k = 0; k < STEPS; ++k) {
    for (i = 0; i < N; ++i) qm[i] = enc_res[i] > 0 ? enc_res[i] * floor(q[i] / enc_res[i] + 0.5) : q[i];
    reference(k * h, x0, ref);
    st = step(ctx, qm, ref, tau);
    if (st) { expect(name, st, 0); return; }
    if (plant_rk4(q, qd, tau, h / PUMA560_TASK_PLANT_SUBSTEPS, PUMA560_TASK_PLANT_SUBSTEPS)) {
      printf("FAIL %s: plant diverged at step %d\n", name, k);
      ++failures;
      return;
    }
  }
  printf("ok %s: %d steps\n", name, STEPS);
}

/* Hostile inputs: non-finite ones must give EINPUT and zero torque and leave
 * the controller able to step; extreme finite ones any status but a crash
 * (a finite result is accepted, so they may leave a state that no longer
 * steps: reset, then it must). */
static void hostile(const char *name, void *ctx, step_fn step, reset_fn reset) {
  static const double q0[N] = PUMA560_TASK_Q0;
  const double bad[] = {NAN, INFINITY, -INFINITY};
  const double extreme[] = {1e300, -1e300, DBL_MIN / 4, DBL_MAX, 0.0};
  double qm[N], ref[18], tau[N], x0[N];
  unsigned b, j;
  int i;
  plant_fk(q0, x0);
  for (b = 0; b < sizeof bad / sizeof bad[0]; ++b)
    for (j = 0; j < N + 18; ++j) {
      memcpy(qm, q0, sizeof qm);
      reference(0.0, x0, ref);
      if (j < N) qm[j] = bad[b]; else ref[j - N] = bad[b];
      for (i = 0; i < N; ++i) tau[i] = 1.0;
      expect(name, step(ctx, qm, ref, tau), PUMA560_EINPUT);
      for (i = 0; i < N; ++i)
        if (tau[i] != 0.0) { printf("FAIL %s: torque not zero after bad input\n", name); ++failures; break; }
    }
  memcpy(qm, q0, sizeof qm);
  reference(0.0, x0, ref);
  expect(name, step(ctx, qm, ref, tau), PUMA560_OK);
  for (b = 0; b < sizeof extreme / sizeof extreme[0]; ++b)
    for (j = 0; j < N + 18; ++j) {
      int st;
      memcpy(qm, q0, sizeof qm);
      reference(0.0, x0, ref);
      if (j < N) qm[j] = extreme[b]; else ref[j - N] = extreme[b];
      st = step(ctx, qm, ref, tau);
      if (st != PUMA560_OK && st != PUMA560_ENONFINITE) expect(name, st, PUMA560_ENONFINITE);
    }
  /* a singular configuration of the operational coordinates (pitch = pi/2 region) */
  for (i = 0; i < N; ++i) qm[i] = 0.0;
  reference(0.0, x0, ref);
  (void)step(ctx, qm, ref, tau);
  memcpy(qm, q0, sizeof qm);
  expect(name, reset(ctx, qm), PUMA560_OK);
  expect(name, step(ctx, qm, ref, tau), PUMA560_OK);
  printf("ok %s: hostile inputs\n", name);
}

static int nn_step(void *c, const double *q, const double *r, double *t) { return puma560_nn_step(c, q, r, t); }
static int id_step(void *c, const double *q, const double *r, double *t) { return puma560_id_step(c, q, r, t); }
static int pd_step(void *c, const double *q, const double *r, double *t) { return puma560_pd_step(c, q, r, t); }
static int nn_reset(void *c, const double *q) { return puma560_nn_reset(c, q); }
static int id_reset(void *c, const double *q) { return puma560_id_reset(c, q); }
static int pd_reset(void *c, const double *q) { return puma560_pd_reset(c, q); }

int main(void) {
  static puma560_nn_ctx nn;
  static puma560_id_ctx id;
  static puma560_pd_ctx pd;
  static const double q0[N] = PUMA560_TASK_Q0;
  expect("nn init", puma560_nn_init(&nn, &PUMA560_NN_PARAMS, q0), 0);
  expect("id init", puma560_id_init(&id, &PUMA560_ID_PARAMS, q0), 0);
  expect("pd init", puma560_pd_init(&pd, &PUMA560_PD_PARAMS, q0), 0);
  closed_loop("nn", &nn, nn_step, PUMA560_NN_PARAMS.enc_res, PUMA560_NN_PARAMS.h);
  closed_loop("id", &id, id_step, PUMA560_ID_PARAMS.enc_res, PUMA560_ID_PARAMS.h);
  closed_loop("pd", &pd, pd_step, PUMA560_PD_PARAMS.enc_res, PUMA560_PD_PARAMS.h);
  hostile("nn", &nn, nn_step, nn_reset);
  hostile("id", &id, id_step, id_reset);
  hostile("pd", &pd, pd_step, pd_reset);
  expect("NULL context", puma560_nn_step(NULL, q0, q0, (double[N]){0}), PUMA560_EBADARG);
  printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures ? 1 : 0;
}
