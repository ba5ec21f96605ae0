/* plant.h: the simulated PUMA 560 of the embedded_loop example, always in double.
 *
 * The generated forward dynamics and forward kinematics, compiled in double
 * whatever casadi_real the controller uses, behind a small API of plain
 * doubles. Every generated symbol is kept private to the plant library
 * (see plant.c), so it links beside the controller's own puma560_fk, which
 * may be float (-DPUMA560_FLOAT=ON).
 */
#ifndef EMBEDDED_LOOP_PLANT_H
#define EMBEDDED_LOOP_PLANT_H

#ifdef __cplusplus
extern "C" {
#endif

#define PLANT_NQ 6

/* n classical Runge-Kutta-4 steps of length dt of q' = qd, qd' = fd(q, qd, tau),
 * tau [N m] held (zero-order hold), in place. 0 on success, 1 if the
 * generated fd failed, 2 if the state is no longer finite. */
int plant_rk4(double *q, double *qd, const double *tau, double dt, int n);

/* Operational coordinates x = (p [m], roll, pitch, yaw [rad]) at q. 0 on success. */
int plant_fk(const double *q, double *x);

#ifdef __cplusplus
}
#endif

#endif /* EMBEDDED_LOOP_PLANT_H */
