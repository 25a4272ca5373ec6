"""vibelib core against its peers, measured in the same run (issue: vibelib core)."""

import time

import numpy as np
import scipy.linalg
import scipy.signal

import vibelib as vl


def best_of(fn, repeat, number):
    """Smallest mean time of ``number`` calls over ``repeat`` rounds (s): least noisy."""
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        best = min(best, (time.perf_counter() - t0) / number)
    return best


def modal_vs_lsim():
    d = vl.rayleigh(vl.report_system(), 0.1, 0.2)
    t = np.arange(501) * 0.1
    pulse = vl.rectangular_pulse(1.0, 5.0, 15.0)
    n = 6
    Minv = np.linalg.inv(d.M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ d.K, -Minv @ d.C]])
    B = np.concatenate([np.zeros(n), Minv[:, 0]])[:, None]
    ss = scipy.signal.StateSpace(A, B, np.eye(2 * n), np.zeros((2 * n, 1)))
    u = vl.report_force_1()(t)   # sampled pulse; zero-order hold makes it exactly the pulse

    def ours():
        return vl.response(d, pulse, t, mass=1, method="modal")

    def peer():
        return scipy.signal.lsim(ss, u, t, interp=False)

    r, (_, y, _) = ours(), peer()
    err = max(np.abs(r.x - y[:, :n].T).max(), np.abs(r.v - y[:, n:].T).max())
    t_ours = best_of(ours, 7, 40)
    t_peer = best_of(peer, 7, 40)
    return t_ours / t_peer, err, t_ours, t_peer


def chain_modes_vs_dense():
    N = 3000
    rng = np.random.default_rng(0)
    s = vl.chain(rng.uniform(1, 10, N), rng.uniform(100, 1000, N + 1))

    def ours():
        return vl.modal_analysis(s)

    def peer():
        return scipy.linalg.eigh(s.K, s.M)

    m = ours()
    w, _ = peer()
    err = np.abs(m.omega_n - np.sqrt(w)).max() / np.sqrt(w).max()
    t_ours = best_of(ours, 2, 1)
    t_peer = best_of(peer, 2, 1)
    return t_ours / t_peer, err, t_ours, t_peer


def run():
    ratio, err, a, b = modal_vs_lsim()
    rows = [("response(modal) / scipy.signal.lsim, report system", ratio, "x", "<= 0.2",
             ratio <= 0.2),
            (f"  (modal {a * 1e3:.3f} ms, lsim {b * 1e3:.3f} ms) max |difference|", err, "m",
             "<= 1e-10", err <= 1e-10)]
    ratio, err, a, b = chain_modes_vs_dense()
    rows += [("modal_analysis / scipy.linalg.eigh(K, M), 3000 masses", ratio, "x", "<= 0.1",
              ratio <= 0.1),
             (f"  (ours {a:.3f} s, dense {b:.3f} s) rel. frequency difference", err, "",
              "<= 1e-10", err <= 1e-10)]
    return rows
