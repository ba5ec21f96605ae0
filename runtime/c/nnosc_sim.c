/* nnosc_sim.c: see nnosc_sim.h. C99, libm only, no heap. */
#include "nnosc_sim.h"

#include <math.h>
#include <string.h>

#define N NNOSC_N

/* Scratch for one call of a generated function. */
typedef struct {
  const double **arg;
  double **res;
  long long *iw;
  double *w;
} scratch;

static int call(const nnosc_fn *fn, scratch *s) {
  return fn->f(s->arg, s->res, s->iw, s->w, 0);
}

static long long max4(long long a, long long b, long long c, long long d) {
  long long m = a > b ? a : b;
  m = m > c ? m : c;
  return m > d ? m : d;
}

static const nnosc_fn *fns(const nnosc_robot *r, int i) {
  const nnosc_fn *all[8];
  all[0] = &r->fd; all[1] = &r->fk; all[2] = &r->nn_observer; all[3] = &r->nn_observer_jac;
  all[4] = &r->nn_control; all[5] = &r->nn_tuning; all[6] = &r->id_control; all[7] = &r->pd_control;
  return all[i];
}

/* Largest sizes over all functions: arg/res slots, iw, w. */
static void sizes(const nnosc_robot *r, long long *arg, long long *res, long long *iw, long long *w) {
  int i;
  *arg = *res = *iw = *w = 0;
  for (i = 0; i < 8; ++i) {
    const nnosc_fn *f = fns(r, i);
    *arg = max4(*arg, f->sz_arg, 0, 0);
    *res = max4(*res, f->sz_res, 0, 0);
    *iw = max4(*iw, f->sz_iw, 0, 0);
    *w = max4(*w, f->sz_w, 0, 0);
  }
}

/* Doubles: function work + RK4 stages + observer solve + w_dot. Pointer
 * slots are carved from the double array too (a double holds a pointer on
 * every supported platform: checked at run time). */
long long nnosc_work_doubles(const nnosc_robot *robot) {
  long long arg, res, iw, w;
  sizes(robot, &arg, &res, &iw, &w);
  return w + 2 * (arg + res) + 8 * N + NNOSC_NOBS * (NNOSC_NOBS + 3) + robot->nw + 64;
}

long long nnosc_work_ints(const nnosc_robot *robot) {
  long long arg, res, iw, w;
  sizes(robot, &arg, &res, &iw, &w);
  return iw + NNOSC_NOBS + 1;
}

static int finite_all(const double *v, long long n) {
  long long i;
  for (i = 0; i < n; ++i)
    if (!isfinite(v[i])) return 0;
  return 1;
}

/* Solve A x = b in place (n x n, column-major), partial pivoting. */
static int solve(double *A, double *b, int n) {
  int i, j, k;
  for (k = 0; k < n; ++k) {
    int p = k;
    double best = fabs(A[k + n * k]);
    for (i = k + 1; i < n; ++i)
      if (fabs(A[i + n * k]) > best) { best = fabs(A[i + n * k]); p = i; }
    if (best == 0.0) return 1;
    if (p != k) {
      for (j = 0; j < n; ++j) { double t = A[k + n * j]; A[k + n * j] = A[p + n * j]; A[p + n * j] = t; }
      { double t = b[k]; b[k] = b[p]; b[p] = t; }
    }
    for (i = k + 1; i < n; ++i) {
      double m = A[i + n * k] / A[k + n * k];
      if (m == 0.0) continue;
      for (j = k; j < n; ++j) A[i + n * j] -= m * A[k + n * j];
      b[i] -= m * b[k];
    }
  }
  for (k = n - 1; k >= 0; --k) {
    double acc = b[k];
    for (j = k + 1; j < n; ++j) acc -= A[k + n * j] * b[j];
    b[k] = acc / A[k + n * k];
  }
  return 0;
}

static int plant_rhs(const nnosc_robot *r, scratch *s, const double *q, const double *qd,
                     const double *tau, double *qdd) {
  s->arg[0] = q; s->arg[1] = qd; s->arg[2] = tau;
  s->res[0] = qdd;
  return call(&r->fd, s);
}

/* One RK4 step of (q, qd) with tau held. */
static int plant_step(const nnosc_robot *r, scratch *s, double *q, double *qd, const double *tau,
                      double h, double *tmp) {
  double *k1 = tmp, *k2 = tmp + N, *k3 = tmp + 2 * N, *k4 = tmp + 3 * N;
  double *qa = tmp + 4 * N, *va = tmp + 5 * N;
  double v1[N], v2[N], v3[N];
  int i, err = 0;
  err |= plant_rhs(r, s, q, qd, tau, k1);
  for (i = 0; i < N; ++i) { qa[i] = q[i] + 0.5 * h * qd[i]; va[i] = qd[i] + 0.5 * h * k1[i]; v1[i] = va[i]; }
  err |= plant_rhs(r, s, qa, va, tau, k2);
  for (i = 0; i < N; ++i) { qa[i] = q[i] + 0.5 * h * v1[i]; va[i] = qd[i] + 0.5 * h * k2[i]; v2[i] = va[i]; }
  err |= plant_rhs(r, s, qa, va, tau, k3);
  for (i = 0; i < N; ++i) { qa[i] = q[i] + h * v2[i]; va[i] = qd[i] + h * k3[i]; v3[i] = va[i]; }
  err |= plant_rhs(r, s, qa, va, tau, k4);
  for (i = 0; i < N; ++i) {
    q[i] += h / 6.0 * (qd[i] + 2.0 * v1[i] + 2.0 * v2[i] + v3[i]);
    qd[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
  return err;
}

static double quantize(double v, double res) {
  return res > 0.0 ? res * floor(v / res + 0.5) : v;
}

static double norm(const double *v, long long n) {
  double acc = 0.0;
  long long i;
  for (i = 0; i < n; ++i) acc += v[i] * v[i];
  return sqrt(acc);
}

typedef struct {
  double tau[N], x[N], xest[N], vest[N], wnorm[8];
} step_out;

/* NN controller: tau from (17), then observer and weights to t + h. */
static int nn_step(const nnosc_robot *r, const nnosc_config *c, nnosc_state *st, scratch *s,
                   const double *qm, const double *ref, double h, double *A, double *rhs, double *wdot,
                   step_out *o) {
  double F[N], sv[N];
  int i, j, err = 0;
  s->arg[0] = qm; s->arg[1] = st->obs; s->arg[2] = st->w; s->arg[3] = ref; s->arg[4] = c->gain_nn;
  s->res[0] = o->tau; s->res[1] = F; s->res[2] = sv; s->res[3] = o->x; s->res[4] = o->vest;
  err |= call(&r->nn_control, s);
  for (i = 0; i < N; ++i) o->xest[i] = st->obs[i];

  s->arg[0] = qm; s->arg[1] = st->obs; s->arg[2] = st->w; s->arg[3] = ref; s->arg[4] = c->gain_nn;
  s->arg[5] = c->tune;
  s->res[0] = wdot;
  err |= call(&r->nn_tuning, s);

  s->arg[0] = qm; s->arg[1] = st->obs; s->arg[2] = ref; s->arg[3] = c->gain_nn;
  s->res[0] = rhs;
  err |= call(&r->nn_observer, s);
  s->res[0] = A;
  err |= call(&r->nn_observer_jac, s);
  if (err) return NNOSC_FNERROR;
  /* (I - h A) d = f; obs += h d */
  for (j = 0; j < NNOSC_NOBS; ++j)
    for (i = 0; i < NNOSC_NOBS; ++i) A[i + NNOSC_NOBS * j] = (i == j ? 1.0 : 0.0) - h * A[i + NNOSC_NOBS * j];
  if (solve(A, rhs, NNOSC_NOBS)) return NNOSC_NONFINITE;
  for (i = 0; i < NNOSC_NOBS; ++i) st->obs[i] += h * rhs[i];
  for (i = 0; i < r->nw; ++i) st->w[i] += h * wdot[i];
  return NNOSC_OK;
}

/* ID and PD: backward-difference velocity of encoder-derived x. */
static int fb_step(const nnosc_robot *r, const nnosc_config *c, nnosc_state *st, scratch *s,
                   const double *qm, const double *ref, double h, step_out *o) {
  double xm[N], F[N];
  int i, err = 0;
  s->arg[0] = qm; s->res[0] = xm;
  err |= call(&r->fk, s);
  if (!st->started) {
    for (i = 0; i < N; ++i) { st->x_prev[i] = xm[i]; st->xd_est[i] = 0.0; }
    st->started = 1;
  }
  {
    double a = c->vel_filter_tc > 0.0 ? h / (c->vel_filter_tc + h) : 1.0;
    for (i = 0; i < N; ++i) {
      double raw = (xm[i] - st->x_prev[i]) / h;
      st->xd_est[i] += a * (raw - st->xd_est[i]);
      st->x_prev[i] = xm[i];
    }
  }
  if (c->controller == NNOSC_ID) {
    s->arg[0] = qm; s->arg[1] = st->xd_est; s->arg[2] = st->int_e; s->arg[3] = ref; s->arg[4] = c->gain_id;
    s->res[0] = o->tau; s->res[1] = F; s->res[2] = o->x;
    err |= call(&r->id_control, s);
  } else {
    s->arg[0] = qm; s->arg[1] = st->xd_est; s->arg[2] = ref; s->arg[3] = c->gain_pd;
    s->res[0] = o->tau; s->res[1] = F; s->res[2] = o->x;
    err |= call(&r->pd_control, s);
  }
  for (i = 0; i < N; ++i) {
    o->xest[i] = xm[i];
    o->vest[i] = st->xd_est[i];
    st->int_e[i] += h * (ref[i] - xm[i]);
  }
  return err ? NNOSC_FNERROR : NNOSC_OK;
}

/* Weight norms at the start of the period, before the tuning step. */
static void weight_norms(const nnosc_robot *r, const nnosc_state *st, double *out) {
  long long off = 0;
  int i;
  for (i = 0; i < 8; ++i) {
    out[i] = st->w ? norm(st->w + off, r->w_block[i]) : 0.0;
    off += r->w_block[i];
  }
}

static void write_log(const nnosc_state *st, const double *ref, const double *xtrue, const step_out *o, int sat,
                      double *rec) {
  int i;
  rec[0] = st->t;
  for (i = 0; i < N; ++i) {
    rec[1 + i] = st->q[i]; rec[7 + i] = st->qd[i]; rec[13 + i] = xtrue[i]; rec[19 + i] = ref[i];
    rec[25 + i] = o->xest[i]; rec[31 + i] = o->vest[i]; rec[37 + i] = o->tau[i];
  }
  for (i = 0; i < 8; ++i) rec[43 + i] = o->wnorm[i];
  rec[51] = sat;
}

int nnosc_run(const nnosc_robot *robot, const nnosc_config *cfg, nnosc_state *state,
              const double *ref, long long n_steps, double *log, long long log_capacity,
              double *work, long long *iwork, long long *steps_done, long long *log_count) {
  long long arg, res, iw, w, k;
  double *p = work;
  scratch s;
  double *A, *rhs, *wdot, *tmp, *xtrue;
  double h;
  int i, status = NNOSC_OK;

  *steps_done = 0;
  *log_count = 0;
  if (!robot || !cfg || !state || !ref || !work || !iwork || cfg->n_sub < 1 || cfg->dt_plant <= 0.0 ||
      cfg->log_every < 1 || (cfg->controller == NNOSC_NN && !state->w) ||
      sizeof(double *) > sizeof(double) || (log_capacity > 0 && !log))
    return NNOSC_BADARG;
  sizes(robot, &arg, &res, &iw, &w);
  s.w = p; p += w;
  s.arg = (const double **)(void *)p; p += arg;
  s.res = (double **)(void *)p; p += res;
  s.iw = iwork;
  A = p; p += NNOSC_NOBS * NNOSC_NOBS;
  rhs = p; p += NNOSC_NOBS;
  wdot = p; p += robot->nw;
  tmp = p; p += 6 * N;
  xtrue = p; p += N;
  h = cfg->n_sub * cfg->dt_plant;

  for (k = 0; k < n_steps; ++k) {
    const double *rk = ref + k * NNOSC_NREF;
    double qm[N];
    step_out o;
    int sat = 0, j;
    for (i = 0; i < N; ++i) qm[i] = quantize(state->q[i], cfg->enc_res[i]);
    weight_norms(robot, state, o.wnorm);

    if (cfg->controller == NNOSC_NN)
      status = nn_step(robot, cfg, state, &s, qm, rk, h, A, rhs, wdot, &o);
    else
      status = fb_step(robot, cfg, state, &s, qm, rk, h, &o);
    if (status != NNOSC_OK) break;
    for (i = 0; i < N; ++i) {
      if (o.tau[i] > cfg->tau_max[i]) { o.tau[i] = cfg->tau_max[i]; sat = 1; }
      if (o.tau[i] < -cfg->tau_max[i]) { o.tau[i] = -cfg->tau_max[i]; sat = 1; }
    }
    if (!finite_all(o.tau, N) || !finite_all(state->obs, NNOSC_NOBS) ||
        (state->w && !finite_all(state->w, robot->nw))) {
      status = NNOSC_NONFINITE;
      break;
    }
    if (k % cfg->log_every == 0 && *log_count < log_capacity) {
      s.arg[0] = state->q; s.res[0] = xtrue;
      if (call(&robot->fk, &s)) { status = NNOSC_FNERROR; break; }
      write_log(state, rk, xtrue, &o, sat, log + *log_count * NNOSC_LOG_WIDTH);
      ++*log_count;
    }
    for (j = 0; j < cfg->n_sub; ++j)
      if (plant_step(robot, &s, state->q, state->qd, o.tau, cfg->dt_plant, tmp)) { status = NNOSC_FNERROR; break; }
    if (status != NNOSC_OK) break;
    if (!finite_all(state->q, N) || !finite_all(state->qd, N)) { status = NNOSC_NONFINITE; break; }
    state->t += h;
    state->step += 1;
    ++*steps_done;
  }
  return status;
}
