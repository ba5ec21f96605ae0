/* Host, float build (-Dcasadi_real=float): step the NN controller from init
 * over the recorded inputs and write its torques as the reference header
 * for the Cortex-M4 replay.
 *
 * usage: host_replay OUT.h   (recorded_inputs.h and puma560_params.h on the
 * include path, compiled with -DREC_WITH_DOUBLE_TAU) */
#include <math.h>
#include <stdio.h>

#include "puma560_ctrl.h"
#include "puma560_params.h"
#include "recorded_inputs.h"
#include "compare.h"

static puma560_nn_ctx ctx;
static float tau_log[REC_STEPS][PUMA560_NQ];

int main(int argc, char **argv) {
  const puma560_nn_params *p = &PUMA560_NN_PARAMS;
  float max_vs_double = 0, dw2 = 0, w2 = 0;
  int st, k, i, status = PUMA560_OK;
  const float *w;
  FILE *f;

  if (argc != 2) {
    fprintf(stderr, "usage: %s OUT.h\n", argv[0]);
    return 2;
  }
  st = puma560_nn_init(&ctx, p, REC_QM0[0]);
  for (k = 0; k < REC_STEPS && st == PUMA560_OK; ++k) {
    st = puma560_nn_step(&ctx, REC_QM[k], REC_REF[k], tau_log[k]);
    for (i = 0; i < PUMA560_NQ; ++i) {
      float d = nnosc_rel_diff(tau_log[k][i], (float)REC_TAU_DOUBLE[k][i], p->tau_max[i]);
      if (d > max_vs_double) max_vs_double = d;
    }
  }
  if (st != PUMA560_OK) {
    fprintf(stderr, "step %d: status %d\n", k - 1, st);
    status = st;
  }
  w = puma560_nn_weights(&ctx);
  for (i = 0; i < PUMA560_NN_NW; ++i) {
    dw2 += (w[i] - p->w0[i]) * (w[i] - p->w0[i]);
    w2 += p->w0[i] * p->w0[i];
  }
  if (!(f = fopen(argv[1], "w"))) return 1;
  fprintf(f, "/* Torques of the host float build over the recorded inputs [N m], written by\n"
             " * firmware/cortex_m4/host_replay.c. */\n");
  fprintf(f, "#define REC_STATUS_HOST %d\n", status);
  fprintf(f, "static const float REC_TAU_HOST[%d][%d] = {\n", REC_STEPS, PUMA560_NQ);
  for (k = 0; k < REC_STEPS; ++k) {
    fputs("  {", f);
    for (i = 0; i < PUMA560_NQ; ++i) fprintf(f, "%s%.9ef", i ? ", " : "", (double)tau_log[k][i]);
    fputs("},\n", f);
  }
  fputs("};\n", f);
  fclose(f);
  printf("host_status %d steps %d\n", status, REC_STEPS);
  printf("host_float_vs_double_max_rel_diff %.6e\n", (double)max_vs_double);
  printf("weights_dw_l2 %.6e w0_l2 %.6e\n", sqrt((double)dw2), sqrt((double)w2));
  return status != PUMA560_OK;
}
