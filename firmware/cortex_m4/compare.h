/* The torque comparison shared by the replays.
 *
 * Relative difference of a torque a against a reference b on joint j:
 *   |a - b| / max(|b|, floor_j),   floor_j = NNOSC_TAU_FLOOR_FRAC * tau_max_j,
 * i.e. torques below 1 % of the joint's limit (0.2 .. 1.9 N m for the PUMA)
 * count as that value, so a zero crossing does not blow the ratio up.
 * Why 1 %: any float build carries a torque noise of about
 * K_v ulp(x) / h |J| ~ 80 * 6e-8 / 1e-3 ~ 5e-3 N m (the observer turns a one-ulp
 * difference of x into a velocity difference of ulp/h), measured 1.4e-2 N m
 * between two host float builds (with and without FMA) as well as between
 * ARM and host; a floor well above that noise measures the torque agreement,
 * not the noise near zero. The replays report the largest over all steps and
 * joints. */
#ifndef NNOSC_FW_COMPARE_H
#define NNOSC_FW_COMPARE_H

#include <math.h>

#define NNOSC_TAU_FLOOR_FRAC 1e-2f

static inline float nnosc_rel_diff(float a, float b, float tau_max) {
  float fl = NNOSC_TAU_FLOOR_FRAC * tau_max, s = fabsf(b);
  return fabsf(a - b) / (s > fl ? s : fl);
}

#endif
