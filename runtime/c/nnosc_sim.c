/* nnosc_sim.c: see nnosc_sim.h. C99, libm only, no heap. */
#include "nnosc_sim.h"

#include <math.h>
#include <string.h>

#include NNOSC_CTRL_HEADER

#define CAT_(a, b) a##b
#define CAT(a, b) CAT_(a, b)
#define R(name) CAT(NNOSC_ROBOT, name)    /* R(_fd): <robot>_fd */
#define RU(name) CAT(NNOSC_ROBOT_UP, name) /* RU(_NQ): <ROBOT>_NQ */

#define N RU(_NQ)
#define NREF RU(_NREF)
#define NW RU(_NN_NW)

/* The weight blocks' element counts, in storage order (for the log's norms). */
static const long w_block[8] = {
  RU(_NN_OFF_V_M) - RU(_NN_OFF_W_M), RU(_NN_OFF_W_B) - RU(_NN_OFF_V_M),
  RU(_NN_OFF_V_B) - RU(_NN_OFF_W_B), RU(_NN_OFF_W_G) - RU(_NN_OFF_V_B),
  RU(_NN_OFF_V_G) - RU(_NN_OFF_W_G), RU(_NN_OFF_W_F) - RU(_NN_OFF_V_G),
  RU(_NN_OFF_V_F) - RU(_NN_OFF_W_F), NW - RU(_NN_OFF_V_F)};

#define FD_W (RU(_FD_SZ_W) > RU(_FK_SZ_W) ? RU(_FD_SZ_W) : RU(_FK_SZ_W))

typedef struct {
  int controller, n_sub, log_every, ctrl_status;
  double h, dt, t;
  long long step;
  double q[N], qd[N];
  const double *enc_res, *tau_max;
  union {
    R(_nn_ctx) nn;
    R(_id_ctx) id;
    R(_pd_ctx) pd;
  } c;
  /* plant work */
  const double *arg[RU(_FD_SZ_ARG) + RU(_FK_SZ_ARG)];
  double *res[RU(_FD_SZ_RES) + RU(_FK_SZ_RES)];
  long long iw[RU(_FD_SZ_IW) + RU(_FK_SZ_IW) + 1];
  double w[FD_W + 1];
} sim_t;

long long nnosc_sim_size(void) { return (long long)sizeof(sim_t); }

static int finite_all(const double *v, long n) {
  long i;
  for (i = 0; i < n; ++i)
    if (!isfinite(v[i])) return 0;
  return 1;
}

static double quantize(double v, double res) {
  return res > 0.0 ? res * floor(v / res + 0.5) : v;
}

static double norm(const double *v, long n) {
  double acc = 0.0;
  long i;
  for (i = 0; i < n; ++i) acc += v[i] * v[i];
  return sqrt(acc);
}

static int fd(sim_t *s, const double *q, const double *qd, const double *tau, double *qdd) {
  s->arg[0] = q; s->arg[1] = qd; s->arg[2] = tau;
  s->res[0] = qdd;
  return R(_fd)(s->arg, s->res, s->iw, s->w, 0);
}

/* One RK4 step of (q, qd) with tau held. */
static int plant_step(sim_t *s, const double *tau, double h) {
  double k1[N], k2[N], k3[N], k4[N], qa[N], va[N], v1[N], v2[N], v3[N];
  double *q = s->q, *qd = s->qd;
  int i, err = 0;
  err |= fd(s, q, qd, tau, k1);
  for (i = 0; i < N; ++i) { qa[i] = q[i] + 0.5 * h * qd[i]; va[i] = qd[i] + 0.5 * h * k1[i]; v1[i] = va[i]; }
  err |= fd(s, qa, va, tau, k2);
  for (i = 0; i < N; ++i) { qa[i] = q[i] + 0.5 * h * v1[i]; va[i] = qd[i] + 0.5 * h * k2[i]; v2[i] = va[i]; }
  err |= fd(s, qa, va, tau, k3);
  for (i = 0; i < N; ++i) { qa[i] = q[i] + h * v2[i]; va[i] = qd[i] + h * k3[i]; v3[i] = va[i]; }
  err |= fd(s, qa, va, tau, k4);
  for (i = 0; i < N; ++i) {
    q[i] += h / 6.0 * (qd[i] + 2.0 * v1[i] + 2.0 * v2[i] + v3[i]);
    qd[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
  return err;
}

int nnosc_sim_init(void *sim, int controller, const void *params, const double *q0, int n_sub, int log_every) {
  sim_t *s = (sim_t *)sim;
  double qm[N];
  int i;
  if (!s || !params || !q0 || n_sub < 1 || log_every < 1) return NNOSC_BADARG;
  memset(s, 0, sizeof *s);
  s->controller = controller;
  s->n_sub = n_sub;
  s->log_every = log_every;
  switch (controller) {
    case NNOSC_NN: {
      const R(_nn_params) *p = (const R(_nn_params) *)params;
      s->h = p->h; s->enc_res = p->enc_res; s->tau_max = p->tau_max;
      break;
    }
    case NNOSC_ID: {
      const R(_id_params) *p = (const R(_id_params) *)params;
      s->h = p->h; s->enc_res = p->enc_res; s->tau_max = p->tau_max;
      break;
    }
    case NNOSC_PD: {
      const R(_pd_params) *p = (const R(_pd_params) *)params;
      s->h = p->h; s->enc_res = p->enc_res; s->tau_max = p->tau_max;
      break;
    }
    default: return NNOSC_BADARG;
  }
  if (!(s->h > 0.0) || !isfinite(s->h)) return NNOSC_BADARG;
  s->dt = s->h / n_sub;
  for (i = 0; i < N; ++i) { s->q[i] = q0[i]; qm[i] = quantize(q0[i], s->enc_res[i]); }
  if (controller == NNOSC_NN) s->ctrl_status = R(_nn_init)(&s->c.nn, (const R(_nn_params) *)params, qm);
  if (controller == NNOSC_ID) s->ctrl_status = R(_id_init)(&s->c.id, (const R(_id_params) *)params, qm);
  if (controller == NNOSC_PD) s->ctrl_status = R(_pd_init)(&s->c.pd, (const R(_pd_params) *)params, qm);
  return s->ctrl_status ? NNOSC_CONTROLLER : NNOSC_OK;
}

static void weight_norms(const sim_t *s, double *out) {
  long off = 0;
  int i;
  const double *w = s->controller == NNOSC_NN ? R(_nn_weights)(&s->c.nn) : NULL;
  for (i = 0; i < 8; ++i) {
    out[i] = w ? norm(w + off, w_block[i]) : 0.0;
    off += w_block[i];
  }
}

int nnosc_sim_run(void *sim, const double *ref, long long n_steps, double *log, long long log_capacity,
                  long long *steps_done, long long *log_count) {
  sim_t *s = (sim_t *)sim;
  long long k;
  int i, j;
  if (!s || !ref || !steps_done || !log_count || (log_capacity > 0 && !log)) return NNOSC_BADARG;
  *steps_done = 0;
  *log_count = 0;
  for (k = 0; k < n_steps; ++k) {
    const double *rk = ref + k * NREF;
    double qm[N], tau[N], xest[N], wnorm[8], xtrue[N];
    const double *vest;
    int sat;
    for (i = 0; i < N; ++i) qm[i] = quantize(s->q[i], s->enc_res[i]);
    weight_norms(s, wnorm);
    if (s->controller == NNOSC_NN) {
      memcpy(xest, s->c.nn.obs, sizeof xest); /* xhat at t_k, before the step */
      s->ctrl_status = R(_nn_step)(&s->c.nn, qm, rk, tau);
      vest = s->c.nn.xhat_dot;
      sat = s->c.nn.saturated;
    } else if (s->controller == NNOSC_ID) {
      s->ctrl_status = R(_id_step)(&s->c.id, qm, rk, tau);
      memcpy(xest, s->c.id.x, sizeof xest);
      vest = s->c.id.xd_est;
      sat = s->c.id.saturated;
    } else {
      s->ctrl_status = R(_pd_step)(&s->c.pd, qm, rk, tau);
      memcpy(xest, s->c.pd.x, sizeof xest);
      vest = s->c.pd.xd_est;
      sat = s->c.pd.saturated;
    }
    if (s->ctrl_status) return NNOSC_CONTROLLER;
    if (s->step % s->log_every == 0 && *log_count < log_capacity) {
      double *rec = log + *log_count * NNOSC_LOG_WIDTH;
      if (R(_ctrl_fk)(s->q, xtrue, s->arg, s->res, s->iw, s->w)) return NNOSC_FNERROR;
      rec[0] = s->t;
      for (i = 0; i < N; ++i) {
        rec[1 + i] = s->q[i]; rec[7 + i] = s->qd[i]; rec[13 + i] = xtrue[i]; rec[19 + i] = rk[i];
        rec[25 + i] = xest[i]; rec[31 + i] = vest[i]; rec[37 + i] = tau[i];
      }
      for (i = 0; i < 8; ++i) rec[43 + i] = wnorm[i];
      rec[51] = sat ? 1.0 : 0.0;
      ++*log_count;
    }
    for (j = 0; j < s->n_sub; ++j)
      if (plant_step(s, tau, s->dt)) return NNOSC_FNERROR;
    if (!finite_all(s->q, N) || !finite_all(s->qd, N)) return NNOSC_NONFINITE;
    s->t += s->h;
    s->step += 1;
    ++*steps_done;
  }
  return NNOSC_OK;
}

double nnosc_sim_time(const void *sim) { return ((const sim_t *)sim)->t; }

void nnosc_sim_plant(const void *sim, double *q, double *qd) {
  const sim_t *s = (const sim_t *)sim;
  memcpy(q, s->q, sizeof s->q);
  memcpy(qd, s->qd, sizeof s->qd);
}

int nnosc_sim_controller_status(const void *sim) { return ((const sim_t *)sim)->ctrl_status; }

const double *nnosc_sim_weights(const void *sim) {
  const sim_t *s = (const sim_t *)sim;
  return s->controller == NNOSC_NN ? R(_nn_weights)(&s->c.nn) : NULL;
}
