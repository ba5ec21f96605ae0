/* nnosc_sim.h: closed-loop simulation core of nnosc.
 *
 * A sampled controller (1 kHz, zero-order hold) drives a simulated arm whose
 * dynamics are integrated at a finer fixed step. The robot is a table of
 * generated functions (see the robot's own header); all memory is provided
 * by the caller; nothing is allocated, nothing global is touched.
 *
 * One control period of length h = n_sub * dt_plant, at t_k = k h:
 *   1. q_m = encoder reading: q rounded to a multiple of enc_res (rad).
 *   2. the controller computes tau_k from q_m and its own state, then tau_k
 *      is clipped to +-tau_max (actuator limits, N m).
 *   3. the controller state advances to t_{k+1}:
 *        NN:  observer state (xhat, z, int e) by one linearly implicit
 *             (Rosenbrock-Euler) step, obs += h (I - h A)^-1 f(obs), with
 *             A = d f / d obs from the generated analytic Jacobian; f is
 *             linear in obs, so this is backward Euler, stable for any
 *             observer gain. Weights by explicit Euler, w += h w_dot:
 *             the tuning laws are slow next to the 1 kHz rate.
 *        ID, PD: velocity by backward difference of encoder-derived x,
 *             through a first-order low-pass of time constant vel_filter_tc
 *             (0: none); int e by the rectangle rule.
 *   4. the plant (fd: rigid body + armature + friction (6)) is integrated
 *      over [t_k, t_{k+1}] by n_sub classical Runge-Kutta-4 steps with
 *      tau_k held.
 *
 * Units: SI throughout (m, rad, s, N, N m).
 */
#ifndef NNOSC_SIM_H
#define NNOSC_SIM_H

#ifdef __cplusplus
extern "C" {
#endif

#define NNOSC_N 6          /* joints / operational coordinates */
#define NNOSC_NOBS 18      /* observer state: xhat, z, int e */
#define NNOSC_NREF 18      /* reference sample: x_d, xd_d, xdd_d */
#define NNOSC_LOG_WIDTH 52 /* doubles per log record, layout below */

/* Controller choice. */
enum nnosc_controller { NNOSC_NN = 0, NNOSC_ID = 1, NNOSC_PD = 2 };

/* Return codes of nnosc_run. */
enum nnosc_status {
  NNOSC_OK = 0,
  NNOSC_NONFINITE = 1, /* NaN or inf in the plant or controller state */
  NNOSC_BADARG = 2,    /* inconsistent sizes or pointers */
  NNOSC_FNERROR = 3    /* a generated function returned non-zero */
};

/* A generated function (CasADi calling convention) and its work sizes. */
typedef int (*nnosc_casadi_fn)(const double **arg, double **res, long long *iw, double *w, int mem);
typedef struct {
  nnosc_casadi_fn f;
  long long sz_arg, sz_res, sz_iw, sz_w;
} nnosc_fn;

/* The robot: generated functions of one robot folder. */
typedef struct {
  int nw;                     /* length of the NN weight vector */
  long long w_block[8];       /* element counts of W_M V_M W_B V_B W_g V_g W_f V_f */
  nnosc_fn fd;                /* (q, qd, tau) -> qdd */
  nnosc_fn fk;                /* q -> x */
  nnosc_fn nn_observer;       /* (q_m, obs, ref, gain) -> obs_dot */
  nnosc_fn nn_observer_jac;   /* ... -> d obs_dot / d obs (18x18) */
  nnosc_fn nn_control;        /* (q_m, obs, w, ref, gain) -> tau, F, s, x, xhat_dot */
  nnosc_fn nn_tuning;         /* (q_m, obs, w, ref, gain, tune) -> w_dot */
  nnosc_fn id_control;        /* (q_m, xd_est, int_e, ref, gain) -> tau, F, x */
  nnosc_fn pd_control;        /* (q_m, xd_est, ref, gain) -> tau, F, x */
} nnosc_robot;

/* Simulation and controller settings. */
typedef struct {
  int controller;           /* enum nnosc_controller */
  int n_sub;                /* plant steps per control period (>= 1) */
  double dt_plant;          /* plant step, s */
  double tau_max[NNOSC_N];  /* actuator torque limits, N m (> 0) */
  double enc_res[NNOSC_N];  /* encoder resolution, rad (0: exact) */
  double gain_nn[5 * NNOSC_N]; /* Lambda_1, Lambda_i, Lambda_2, I_D, K_v */
  double tune[4 * NNOSC_N + 5]; /* F_M F_B F_g F_f (per output row), G_M G_B G_g G_f kappa */
  double gain_id[3 * NNOSC_N]; /* K_P [1/s^2], K_D [1/s], K_I [1/s^3] */
  double gain_pd[2 * NNOSC_N]; /* K_P [N/m], K_D [N s/m] */
  double vel_filter_tc;     /* backward-difference low-pass time constant, s */
  int log_every;            /* log one record every log_every control periods */
} nnosc_config;

/* Plant and controller state; the caller owns w (nw doubles). */
typedef struct {
  double t;                 /* time, s */
  long long step;           /* control periods done */
  double q[NNOSC_N];        /* true joint angles, rad */
  double qd[NNOSC_N];       /* true joint velocities, rad/s */
  double obs[NNOSC_NOBS];   /* NN: xhat, z, int e */
  double *w;                /* NN: weight estimates, nw doubles */
  double x_prev[NNOSC_N];   /* ID, PD: previous encoder-derived x */
  double xd_est[NNOSC_N];   /* ID, PD: filtered velocity estimate */
  double int_e[NNOSC_N];    /* ID: integral of e */
  int started;              /* ID, PD: x_prev valid */
} nnosc_state;

/* Log record (NNOSC_LOG_WIDTH doubles), at the start of a control period:
 *   0       t
 *   1..6    q          7..12  qd         13..18 x (true, from q)
 *   19..24  x_d        25..30 xhat (NN) or x from encoders (ID, PD)
 *   31..36  velocity estimate (NN: xhat_dot; ID, PD: xd_est)
 *   37..42  tau (after clipping)
 *   43..50  weight norms |W_M| |V_M| |W_B| |V_B| |W_g| |V_g| |W_f| |V_f| (Frobenius)
 *   51      1 if any torque was clipped, else 0
 */

/* Work sizes for nnosc_run: doubles and long longs. */
long long nnosc_work_doubles(const nnosc_robot *robot);
long long nnosc_work_ints(const nnosc_robot *robot);

/* Run n_steps control periods from *state, reading ref[k * NNOSC_NREF ...]
 * for period k (caller provides n_steps samples), writing up to log_capacity
 * records into log. On return *steps_done holds the periods completed and
 * *log_count the records written. On NNOSC_NONFINITE the state is where the
 * run stopped (it may hold the non-finite values); the log ends with the
 * last finite period.
 * Returns an enum nnosc_status. */
int nnosc_run(const nnosc_robot *robot, const nnosc_config *cfg, nnosc_state *state,
              const double *ref, long long n_steps, double *log, long long log_capacity,
              double *work, long long *iwork, long long *steps_done, long long *log_count);

#ifdef __cplusplus
}
#endif

#endif /* NNOSC_SIM_H */
