/* nnosc_sim.h: closed-loop simulation core of nnosc.
 *
 * A sampled controller (zero-order hold) drives a simulated arm whose
 * dynamics are integrated at a finer fixed step. The controller is the
 * robot's generated controller library (<robot>_ctrl.h): the simulator calls
 * the same init and step that firmware links. The core is compiled once per
 * robot, with
 *   -DNNOSC_ROBOT=<robot> -DNNOSC_ROBOT_UP=<ROBOT> -DNNOSC_CTRL_HEADER="<robot>_ctrl.h"
 *   -I<generated folder>
 * All memory is the caller's (one nnosc_sim block of nnosc_sim_size() bytes,
 * and the controller's params, which must outlive it); nothing is allocated,
 * nothing global is touched.
 *
 * One control period of length h = params.h = n_sub * dt_plant, at t_k = k h:
 *   1. q_m = encoder reading: q rounded to a multiple of params.enc_res.
 *   2. tau_k = <robot>_<c>_step(ctx, q_m, ref_k): the controller computes the
 *      torque (clipped to +-params.tau_max) and advances its own state
 *      (observer and weights, or velocity filter and integral) to t_k+1.
 *   3. the plant (fd: rigid body + armature + friction (6)) is integrated
 *      over [t_k, t_k+1] by n_sub classical Runge-Kutta-4 steps with tau_k held.
 *
 * Units: SI throughout (m, rad, s, N, N m).
 */
#ifndef NNOSC_SIM_H
#define NNOSC_SIM_H

#ifdef __cplusplus
extern "C" {
#endif

#define NNOSC_LOG_WIDTH 52 /* doubles per log record, layout below */

/* Controller choice. */
enum nnosc_controller { NNOSC_NN = 0, NNOSC_ID = 1, NNOSC_PD = 2 };

/* Return codes of the core. */
enum nnosc_status {
  NNOSC_OK = 0,
  NNOSC_NONFINITE = 1, /* NaN or inf in the plant state */
  NNOSC_BADARG = 2,    /* inconsistent sizes, pointers or settings */
  NNOSC_FNERROR = 3,   /* a generated function returned non-zero */
  NNOSC_CONTROLLER = 4 /* the controller's init or step failed; see nnosc_sim_controller_status */
};

/* Log record (NNOSC_LOG_WIDTH doubles), one per logged control period:
 *   0       t (start of the period)
 *   1..6    q          7..12  qd         13..18 x (true, from q)
 *   19..24  x_d        25..30 xhat at t (NN) or x from encoders (ID, PD)
 *   31..36  velocity estimate of the step (NN: xhat_dot; ID, PD: xd_est)
 *   37..42  tau (after clipping)
 *   43..50  weight norms |W_M| |V_M| |W_B| |V_B| |W_g| |V_g| |W_f| |V_f| at t (Frobenius)
 *   51      1 if any torque was clipped, else 0
 */

/* Bytes of the simulation block. */
long long nnosc_sim_size(void);

/* Set up a simulation at rest at q0 [rad]: params points to the controller's
 * <robot>_<c>_params; the controller is initialised with the first encoder
 * reading of q0. Returns an enum nnosc_status. */
int nnosc_sim_init(void *sim, int controller, const void *params, const double *q0, int n_sub, int log_every);

/* Run n_steps control periods, reading ref[k * NREF ...] for period k and
 * writing up to log_capacity records into log. *steps_done holds the periods
 * completed and *log_count the records written; the log ends with the last
 * completed period. Returns an enum nnosc_status. */
int nnosc_sim_run(void *sim, const double *ref, long long n_steps, double *log, long long log_capacity,
                  long long *steps_done, long long *log_count);

/* Plant time [s], q, qd; the controller's last status; its current weights
 * (NN; NULL otherwise). */
double nnosc_sim_time(const void *sim);
void nnosc_sim_plant(const void *sim, double *q, double *qd);
int nnosc_sim_controller_status(const void *sim);
const double *nnosc_sim_weights(const void *sim);

#ifdef __cplusplus
}
#endif

#endif /* NNOSC_SIM_H */
