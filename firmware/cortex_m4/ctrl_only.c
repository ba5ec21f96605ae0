/* Controller-only Cortex-M4F image, for the size figures: the NN controller
 * (init + step) and what it pulls in from libm/libc, no printf, no
 * semihosting I/O (startup.c with -DNNOSC_BARE). It steps a few samples at
 * the task's start so it can also run under QEMU (exit status 0 when every
 * step returned PUMA560_OK). The inputs are volatile so nothing is folded. */
#include "puma560_ctrl.h"
#include "puma560_params.h"

static puma560_nn_ctx ctx;
static volatile float in_q[PUMA560_NQ] = PUMA560_TASK_Q0;
static volatile float in_x[PUMA560_NQ] = PUMA560_TASK_CENTER;
volatile float out_tau[PUMA560_NQ];

int main(void) {
  float q[PUMA560_NQ], ref[PUMA560_NREF] = {0}, tau[PUMA560_NQ];
  int i, k, st;

  for (i = 0; i < PUMA560_NQ; ++i) q[i] = in_q[i], ref[i] = in_x[i];
  ref[PUMA560_TASK_AXIS_A] += (float)PUMA560_TASK_RADIUS;
  st = puma560_nn_init(&ctx, &PUMA560_NN_PARAMS, q);
  for (k = 0; k < 10 && st == PUMA560_OK; ++k) {
    st = puma560_nn_step(&ctx, q, ref, tau);
    for (i = 0; i < PUMA560_NQ; ++i) out_tau[i] = tau[i];
  }
  return st;
}
