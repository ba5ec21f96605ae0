"""Independent numpy evaluation of the controller equations (17)-(37), (52)-(59)."""

from __future__ import annotations

import numpy as np


def act(u, kind):
    if kind == "sigmoid":
        s = 1.0 / (1.0 + np.exp(-u))
        return s, s * (1.0 - s)
    t = np.tanh(u)
    return t, 1.0 - t**2


def split(w, layout):
    """Weight blocks from the manifest's layout (column-major storage)."""
    out, i = {}, 0
    for name, (r, c) in layout["blocks"]:
        out[name] = w[i:i + r * c].reshape((r, c), order="F")
        i += r * c
    return out


def controller(x, J, q, obs, w, ref, gain, tune, layout):
    """Returns tau, F, s, obs_dot, w_dot by explicit loops over (52)-(59)."""
    n = 6
    xhat, z, ie = obs[:n], obs[n:2 * n], obs[2 * n:]
    x_d, xd_d, xdd_d = ref[:n], ref[n:2 * n], ref[2 * n:]
    lam1, lami, lam2, i_d, kv = (gain[k * n:(k + 1) * n] for k in range(5))
    xt = x - xhat
    xhat_dot = z + (i_d + lam2) * xt
    e = x_d - x
    xdd_r = xdd_d + lam1 * (xd_d - xhat_dot) + lami * e
    xd_r = xd_d + lam1 * (x_d - xhat) + lami * ie
    xd_0 = xhat_dot - lam2 * xt
    s = xd_r - xd_0
    obs_dot = np.concatenate([xhat_dot, xdd_r + i_d * lam2 * xt, e])
    qhat_dot = np.linalg.solve(J, xhat_dot)
    blk = split(w, layout)
    inputs = {"M": np.r_[1.0, q], "B": np.r_[1.0, q, xd_0], "g": np.r_[1.0, q], "f": np.r_[1.0, q, qhat_dot]}
    F_M, F_B, F_g, F_f = (tune[i * n:(i + 1) * n] for i in range(4))
    G_M, G_B, G_g, G_f, kappa = tune[4 * n:]
    rates = {"M": (F_M, G_M), "B": (F_B, G_B), "g": (F_g, G_g), "f": (F_f, G_f)}
    F = kv * s
    w_dot = []
    for tag in "MBgf":
        W, V, zin = blk[f"W_{tag}"], blk[f"V_{tag}"], inputs[tag]
        sig, dsig = act(V.T @ zin, layout["activation"])
        k = sig.size
        Fr, Gr = rates[tag]
        if tag in "MB":
            a = xdd_r if tag == "M" else xd_r
            Y = np.zeros((n, n))
            Wd = np.zeros_like(W)
            back = np.zeros(k)
            for i in range(n):
                for j in range(n):
                    col = i + n * j
                    Y[i, j] = W[:, col] @ sig  # (36)
                    Wd[:, col] = Fr[i] * (sig * s[i] * a[j] - kappa * W[:, col])  # (52), (54)
                    back += W[:, col] * s[i] * a[j]
            F = F + Y @ a
        else:
            y = W.T @ sig  # (35)
            Wd = np.zeros_like(W)
            back = np.zeros(k)
            for i in range(n):
                Wd[:, i] = Fr[i] * (sig * s[i] - kappa * W[:, i])  # (56), (58)
                back += W[:, i] * s[i]
            F = F + y
        Vd = np.zeros_like(V)
        for kk in range(k):
            Vd[:, kk] = Gr * (zin * dsig[kk] * back[kk] - kappa * V[:, kk])  # (53), (55), (57), (59)
        w_dot += [Wd.ravel(order="F"), Vd.ravel(order="F")]
    return J.T @ F, F, s, obs_dot, np.concatenate(w_dot)
