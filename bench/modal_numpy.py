#!/usr/bin/python3
"""Plain vectorised numpy implementation of one model-B impact (the same run
as bench_modal: sym4 Forest-Ruth, dt = 5e-3 R/c, v = 0.1 c, a0 = 500/R, start
and end where the wall energy is 1e-12 of the KE), on the full rim grid:
y = y0 - cos(phi) - G Q with G the dense (nodes x modes) matrix of
g_j(phi) = C_j cos(n_j phi) cos(phi) - S_j sin(n_j phi) sin(phi), trapezoid
on 283 nodes of [-pi/2, pi/2] (the C default), no arc restriction and no
harmonic factorisation.  Mode table from `diskimpact modes`.

usage: OPENBLAS_NUM_THREADS=1 /usr/bin/python3 bench/modal_numpy.py build/diskimpact [30 30] [repeats]
"""
import subprocess, sys, time
import numpy as np

binary = sys.argv[1]
nmax, kmax = (sys.argv[2], sys.argv[3]) if len(sys.argv) > 3 else ("30", "30")
reps = int(sys.argv[4]) if len(sys.argv) > 4 else 3
rows = [l for l in subprocess.run([binary, "modes", "--nmax", nmax, "--kmax", kmax], capture_output=True,
                                  text=True, check=True).stdout.splitlines() if l and l[0].isdigit()]
tab = np.array([[float(x) for x in l.split(",")] for l in rows])
n, om, C, S = tab[:, 0], tab[:, 4], tab[:, 5], tab[:, 6]
N = len(om)
a0, V1, v, dt = 500.0, 250.0, 0.1, 5e-3
nq = int(np.ceil(np.pi / min(0.25 / np.sqrt(a0), np.pi / (4 * (int(nmax) + 2))))) + 1 | 1
phi = np.linspace(-np.pi / 2, np.pi / 2, nq)
w = np.full(nq, np.pi / (nq - 1)); w[0] *= 0.5; w[-1] *= 0.5
G = C[None, :] * np.cos(np.outer(phi, n)) * np.cos(phi)[:, None] - S[None, :] * np.sin(np.outer(phi, n)) * np.sin(phi)[:, None]
cphi = np.cos(phi)
w1 = 1.0 / (2.0 - 2.0 ** (1.0 / 3.0)); w0 = 1.0 - 2.0 * w1
A = [w1, w0, w1]; B = [0.5 * w1, 0.5 * (w0 + w1), 0.5 * (w0 + w1), 0.5 * w1]

def wall(y0, Q):
    e = w * np.exp(-a0 * (y0 - cphi - G @ Q))
    s = e.sum()
    return V1 * s, a0 * V1 * s, -a0 * V1 * (G.T @ e)   # energy, -dV/dy0, -dV/dQ

def flow(h, y0, p0, Q, P):
    c, s = np.cos(om * h), np.sin(om * h)
    return y0 + h * p0, p0, c * Q + s * P / om, c * P - s * om * Q

def run():
    ke = 0.5 * v * v
    E0, _, _ = wall(1.0, np.zeros(N))
    y0, p0, Q, P = 1.0 + np.log(E0 / (1e-12 * ke)) / a0, -v, np.zeros(N), np.zeros(N)
    Ew, f0, fQ = wall(y0, Q)
    steps = 0
    while True:
        for k in range(4):
            p0 += B[k] * dt * f0; P = P + B[k] * dt * fQ
            if k < 3:
                y0, p0, Q, P = flow(A[k] * dt, y0, p0, Q, P)
                Ew, f0, fQ = wall(y0, Q)
        steps += 1
        if p0 > 0 and Ew <= 1e-12 * ke:
            return p0 / v, steps
        if steps > 100000:
            raise RuntimeError("no separation")

ts = []
for _ in range(reps):
    t0 = time.perf_counter(); e, steps = run(); ts.append(time.perf_counter() - t0)
print(f"numpy full grid: N = {N}, nodes {nq}, e = {e:.15g}, {steps} steps, median {np.median(ts):.4f} s over {reps}")
