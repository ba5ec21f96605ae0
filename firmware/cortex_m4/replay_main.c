/* Cortex-M4F test harness: step the float NN controller from init over the
 * recorded inputs and compare its torques with the host float build's.
 * Prints (parsed by tests/test_cortex_m4.py):
 *   status S first_bad_step K steps N
 *   max_rel_diff D step K joint J floor_frac F
 *   max_abs_diff A max_abs_frac A'   (A [N m]; A' = max |tau_arm - tau_host| / tau_max_j)
 *   stack_step_bytes B
 *   weights_l1 W
 * and returns 0 if every step returned PUMA560_OK, as the host build did. */
#include <stdint.h>
#include <stdio.h>

#include "puma560_ctrl.h"
#include "puma560_params.h"
#include "recorded_inputs.h"
#include "host_tau.h"
#include "compare.h"

#define PAINT 0xA5A5A5A5u
#define PAINT_BYTES 32768u

static puma560_nn_ctx ctx;

/* Stack high-water mark of the stepping loop: paint PAINT_BYTES below this
 * function's own frame, later find the lowest overwritten word. */
static uint32_t *paint_lo, *paint_hi;

__attribute__((noinline)) static void stack_paint(void) {
  uint32_t sp, *p;
  __asm__ volatile("mov %0, sp" : "=r"(sp));
  paint_hi = (uint32_t *)(sp & ~7u) - 16; /* leave this frame alone */
  paint_lo = paint_hi - PAINT_BYTES / 4;
  for (p = paint_lo; p < paint_hi; ++p) *p = PAINT;
}

static uint32_t stack_used(void) {
  uint32_t *p = paint_lo;
  while (p < paint_hi && *p == PAINT) ++p;
  return (uint32_t)((uintptr_t)paint_hi - (uintptr_t)p);
}

__attribute__((noinline)) static int run(float *max_rel, float *max_abs, float *max_abs_frac, int *at_k, int *at_j,
                                         int *bad_k) {
  const puma560_nn_params *p = &PUMA560_NN_PARAMS;
  float tau[PUMA560_NQ];
  int k, i, st, worst = PUMA560_OK;

  *max_rel = *max_abs = *max_abs_frac = 0;
  *at_k = *at_j = *bad_k = -1;
  st = puma560_nn_init(&ctx, p, REC_QM0[0]);
  if (st != PUMA560_OK) {
    *bad_k = 0;
    return st;
  }
  for (k = 0; k < REC_STEPS; ++k) {
    st = puma560_nn_step(&ctx, REC_QM[k], REC_REF[k], tau);
    if (st != PUMA560_OK && worst == PUMA560_OK) {
      worst = st;
      *bad_k = k;
    }
    for (i = 0; i < PUMA560_NQ; ++i) {
      float d = nnosc_rel_diff(tau[i], REC_TAU_HOST[k][i], p->tau_max[i]);
      float a = fabsf(tau[i] - REC_TAU_HOST[k][i]);
      if (d > *max_rel || d != d) {
        *max_rel = d;
        *at_k = k;
        *at_j = i;
      }
      if (a > *max_abs) *max_abs = a;
      if (a / p->tau_max[i] > *max_abs_frac) *max_abs_frac = a / p->tau_max[i];
    }
#ifdef NNOSC_DUMP /* per-step torques, for looking at a difference */
    printf("tau %d %.9e %.9e %.9e %.9e %.9e %.9e\n", k, (double)tau[0], (double)tau[1], (double)tau[2],
           (double)tau[3], (double)tau[4], (double)tau[5]);
#endif
  }
  return worst;
}

int main(void) {
  float max_rel, max_abs, max_abs_frac, l1 = 0;
  int at_k, at_j, bad_k, st, i;
  uint32_t used;
  const float *w;

  stack_paint();
  st = run(&max_rel, &max_abs, &max_abs_frac, &at_k, &at_j, &bad_k);
  used = stack_used();
  w = puma560_nn_weights(&ctx);
  for (i = 0; i < PUMA560_NN_NW; ++i) l1 += fabsf(w[i] - PUMA560_NN_PARAMS.w0[i]);

  printf("status %d first_bad_step %d steps %d host_status %d\n", st, bad_k, REC_STEPS, REC_STATUS_HOST);
  printf("max_rel_diff %.6e step %d joint %d floor_frac %.1e\n", (double)max_rel, at_k, at_j,
         (double)NNOSC_TAU_FLOOR_FRAC);
  printf("max_abs_diff %.6e max_abs_frac %.6e\n", (double)max_abs, (double)max_abs_frac);
  printf("stack_step_bytes %lu\n", (unsigned long)used);
  printf("weights_l1 %.6e\n", (double)l1);
  printf("sizeof_ctx %u sizeof_params %u\n", (unsigned)sizeof ctx, (unsigned)sizeof PUMA560_NN_PARAMS);
  return st != PUMA560_OK || REC_STATUS_HOST != PUMA560_OK;
}
