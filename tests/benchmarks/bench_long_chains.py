"""Long chains (issue 12): vibelib's lowest modes against scipy.sparse.linalg.eigsh in
shift-invert mode on the same matrices, measured in the same run; build cost; response cost.

    .venv/bin/python tests/benchmarks/run.py long_chains
"""

import time
import tracemalloc

import numpy as np
import scipy.sparse.linalg

import vibelib as vl

K_MODES = 10


def _closed_form(n, right, k):
    j = np.arange(1, k + 1)
    if right == "fixed":
        return 2 * np.sin(j * np.pi / (2 * (n + 1)))
    return 2 * np.sin((2 * j - 1) * np.pi / (2 * (2 * n + 1)))


def build(n):
    """Seconds and bytes (peak, traced) to build a uniform n-mass chain."""
    tracemalloc.start()
    t0 = time.perf_counter()
    s = vl.chain(np.ones(n), np.ones(n + 1))
    seconds = time.perf_counter() - t0
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    return s, seconds, peak


def modes_vs_eigsh(n, right):
    """(ours s, eigsh s, our worst relative error, eigsh's worst relative error)."""
    springs = np.ones(n + 1 if right == "fixed" else n)
    s = vl.chain(np.ones(n), springs, right=right)
    ref = _closed_form(n, right, K_MODES)
    t0 = time.perf_counter()
    m = vl.modal_analysis(s, modes=K_MODES)
    t_ours = time.perf_counter() - t0
    sp = s.sparse()
    t0 = time.perf_counter()
    w2, _ = scipy.sparse.linalg.eigsh(sp.K.tocsc(), k=K_MODES, M=sp.M.tocsc(), sigma=0,
                                      which="LM")
    t_peer = time.perf_counter() - t0
    err = np.abs(m.omega_n / ref - 1).max()
    err_peer = np.abs(np.sqrt(np.sort(w2)) / ref - 1).max()
    return t_ours, t_peer, err, err_peer


def response_cost(n):
    """Seconds for vl.response of mass 1 to a pulse, lowest 10 modes + static correction."""
    s = vl.rayleigh(vl.chain(np.ones(n), np.full(n + 1, 1e4)), 0.0, 1e-4)
    t = np.linspace(0.0, 2.0, 201)
    t0 = time.perf_counter()
    vl.response(s, vl.half_sine_pulse(1.0, 0.0, 1.0), t, modes=min(K_MODES, n), of=[1])
    return time.perf_counter() - t0


def full_response_2000():
    """Seconds for the exact response (all 2000 modes) of 3 masses to a 0.1 s pulse."""
    n = 2000
    s = vl.rayleigh(vl.chain(np.ones(n), np.full(n + 1, 1e4)), 0.0, 1e-4)
    t = np.linspace(0.0, 20.0, 2001)
    t0 = time.perf_counter()
    vl.response(s, vl.rectangular_pulse(1.0, 0.0, 0.1), t, of=[1, 1000, 2000])
    return time.perf_counter() - t0


def run():
    rows = []
    s, seconds, peak = build(10 ** 6)
    rows.append(("vl.chain of 10^6 masses: build time", seconds, "s", "<= 2", seconds <= 2))
    rows.append(("  peak traced memory per mass", peak / 10 ** 6, "B", "<= 400",
                 peak / 10 ** 6 <= 400))
    for n, right in ((10 ** 5, "free"), (10 ** 6, "fixed"), (10 ** 6, "free")):
        a, b, err, err_peer = modes_vs_eigsh(n, right)
        label = f"n=10^{int(np.log10(n))} fixed-{right}"
        rows.append((f"modal_analysis(modes=10) / eigsh shift-invert, {label}", a / b, "x",
                     "<= 1", a / b <= 1))
        rows.append((f"  (ours {a:.2f} s, eigsh {b:.2f} s) our worst rel. freq. error", err,
                     "", "<= 1e-10", err <= 1e-10))
        rows.append(("  eigsh's worst relative frequency error (for comparison)", err_peer, "",
                     "(none)", True))
    sec = full_response_2000()
    rows.append(("response, 2000 masses, all modes exact, 2001 times, 3 masses", sec, "s",
                 "<= 10", sec <= 10))
    for n in (2000, 10 ** 4, 10 ** 5, 10 ** 6):
        sec = response_cost(n)
        rows.append((f"response(modes=10, of=[1]), n = {n}, 201 times", sec, "s",
                     "<= 30", sec <= 30))
    return rows
