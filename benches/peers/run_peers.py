#!/usr/bin/env python3
"""Peer integrators on the paper swimmer's (sysQ), for `cargo bench --bench peers`.

The problem: Q' = [(a Q e3 - P Q b) x] Q, b = (sin psi, 0, cos psi),
the full 9-component matrix Q (row-major), from Q(0) = I, at a = 1e-3,
psi = 0.2, over t in [0, 2e4] (mpmath: a shorter span).

Peers:
  * heyoka, f64, tolerance 1e-12 (a, sin psi, cos psi and the 9 entries of P
    are runtime parameters; compilation is timed apart and excluded);
  * heyoka, MPFR (`heyoka.real`) at 128 and 256 bits, tolerance 64 * 2^-bits
    (the tolerance magswim's Taylor uses at that precision), P and the
    parameters at that precision;
  * mpmath's `odefun` (Taylor, by finite differences at raised precision) at
    30 digits over the short span.

P is the same for everyone: by default it is read, at each precision, from the
parameters file that the Rust bench writes (magswim's own P, its exact bits).
The script also computes P from the paper's drag matrix with mpmath, exactly as
magswim does (M = 1/2 D^-1 + 1/2 D^-T, M22 its rotational block,
P = M22 [m x] with m normalised), and reports the largest difference; run
standalone (no --params) it uses that P.

Output: one JSON object per line on stdout (or into --out), each with the
peer's name, what it integrates, precision, tolerance, order, steps, the wall
time of the integration (best of --repeat runs), and Q at the end as decimal
strings at full precision. The Rust side computes the errors against its
reference and prints the table. A missing package is reported as
{"name": ..., "skipped": "reason"}, never as a failure.
"""

import argparse
import json
import math
import os
import sys
import time

try:
    import tomllib
except ImportError:  # Python < 3.11
    tomllib = None

HERE = os.path.dirname(os.path.abspath(__file__))
SWIMMER = os.path.join(HERE, "..", "..", "swimmers", "paper-helix.toml")


# --------------------------------------------------------------------------
# The swimmer's P, computed as magswim computes it (src/swimmer/derived.rs).
# --------------------------------------------------------------------------

def p_from_swimmer_file(path, bits):
    """P = M22 [m x] at `bits` bits, from the decimals as written in the file."""
    import mpmath

    if tomllib is None:
        raise RuntimeError("tomllib needs Python >= 3.11")
    with open(path, "rb") as f:
        raw = tomllib.load(f, parse_float=str)  # keep the decimals as written
    ctx = mpmath.mp.clone()
    ctx.prec = bits
    d = ctx.matrix([[ctx.mpf(str(x)) for x in row] for row in raw["drag"]["matrix"]])
    dinv = ctx.inverse(d)
    half = ctx.mpf(1) / 2
    m22 = ctx.matrix(3, 3)
    for i in range(3):
        for j in range(3):
            m22[i, j] = (dinv[3 + i, 3 + j] + dinv[3 + j, 3 + i]) * half
    m = [ctx.mpf(str(x)) for x in raw["moment"]["m"]]
    big = max(abs(x) for x in m)
    m = [x / big for x in m]
    nrm = ctx.sqrt(sum(x * x for x in m))
    m = [x / nrm for x in m]
    cross = [[0, -m[2], m[1]], [m[2], 0, -m[0]], [-m[1], m[0], 0]]
    p = [[ctx.fsum(m22[i, k] * cross[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    return ctx, p


# --------------------------------------------------------------------------
# The problem at one precision: a, sin psi, cos psi and P as decimal strings.
# --------------------------------------------------------------------------

class Problem:
    def __init__(self, bits, a, sin_psi, cos_psi, p):
        self.bits = bits
        self.a, self.sin_psi, self.cos_psi = a, sin_psi, cos_psi
        self.p = p  # 3 x 3 list of decimal strings

    def pars(self):
        """The 12 runtime parameters: a, sin psi, cos psi, P row-major."""
        return [self.a, self.sin_psi, self.cos_psi] + [x for row in self.p for x in row]


def problem_standalone(bits, a, psi):
    import mpmath

    ctx, p = p_from_swimmer_file(SWIMMER, bits)
    digits = int(bits * math.log10(2)) + 3
    fmt = lambda x: ctx.nstr(x, digits, strip_zeros=False, min_fixed=0, max_fixed=0)
    psi_m = ctx.mpf(repr(psi))
    return Problem(bits, fmt(ctx.mpf(repr(a))), fmt(ctx.sin(psi_m)), fmt(ctx.cos(psi_m)),
                   [[fmt(x) for x in row] for row in p])


def check_p_against_magswim(prob):
    """Largest |P_mpmath - P_magswim| at prob.bits (the two computations round differently)."""
    try:
        import mpmath

        ctx, p = p_from_swimmer_file(SWIMMER, prob.bits)
        return float(max(abs(p[i][j] - ctx.mpf(prob.p[i][j])) for i in range(3) for j in range(3)))
    except Exception as e:  # noqa: BLE001 - informative only
        return f"not checked: {e}"


# --------------------------------------------------------------------------
# (sysQ) for heyoka.
# --------------------------------------------------------------------------

def sysq_heyoka(hy):
    q = hy.make_vars(*[f"q{i}{j}" for i in range(3) for j in range(3)])
    Q = [[q[3 * i + j] for j in range(3)] for i in range(3)]
    a, s, c = hy.par[0], hy.par[1], hy.par[2]
    P = [[hy.par[3 + 3 * i + j] for j in range(3)] for i in range(3)]
    col = lambda j: [Q[i][j] for i in range(3)]
    qb = [s * Q[i][0] + c * Q[i][2] for i in range(3)]  # Q b
    w = [a * Q[i][2] - sum(P[i][k] * qb[k] for k in range(3)) for i in range(3)]
    eqs = []
    for i in range(3):
        for j in range(3):
            v = col(j)
            y, z = (i + 1) % 3, (i + 2) % 3
            eqs.append((Q[i][j], w[y] * v[z] - w[z] * v[y]))  # (w x Q e_j)_i
    return eqs


def sysq6_heyoka(hy):
    """(sysQ) on the columns c1 = Q e1, c3 = Q e3 (6 components), as magswim
    integrates it: w = a c3 - P (sin psi c1 + cos psi c3), cj' = w x cj."""
    v = hy.make_vars("c1x", "c1y", "c1z", "c3x", "c3y", "c3z")
    c1, c3 = v[:3], v[3:]
    a, s, c = hy.par[0], hy.par[1], hy.par[2]
    P = [[hy.par[3 + 3 * i + j] for j in range(3)] for i in range(3)]
    qb = [s * c1[i] + c * c3[i] for i in range(3)]  # Q b
    w = [a * c3[i] - sum(P[i][k] * qb[k] for k in range(3)) for i in range(3)]
    eqs = []
    for col in (c1, c3):
        for i in range(3):
            y, z = (i + 1) % 3, (i + 2) % 3
            eqs.append((col[i], w[y] * col[z] - w[z] * col[y]))
    return eqs


def q_from_columns(st):
    """The 9 entries of Q (row-major) from c1, c3: Q e2 = c3 x c1."""
    c1, c3 = st[:3], st[3:]
    c2 = [c3[1] * c1[2] - c3[2] * c1[1], c3[2] * c1[0] - c3[0] * c1[2], c3[0] * c1[1] - c3[1] * c1[0]]
    return [x for i in range(3) for x in (c1[i], c2[i], c3[i])]


def run_heyoka(prob, t_end, tol, repeat, label, columns=False):
    try:
        import heyoka as hy
        import numpy as np
    except ImportError as e:
        return {"name": label, "skipped": f"heyoka not importable ({e})"}
    eqs = sysq6_heyoka(hy) if columns else sysq_heyoka(hy)
    if columns:
        ident = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0]  # c1 = e1, c3 = e3
    else:
        ident = [1.0 if i == j else 0.0 for i in range(3) for j in range(3)]
    if prob.bits == 53:
        kw = dict(tol=tol, compact_mode=False)
        conv = float
        state0 = np.array(ident)
        pars = np.array([float(x) for x in prob.pars()])
        t_end_v = float(t_end)
        to_str = lambda x: repr(float(x))
    else:
        bits = prob.bits
        conv = lambda x: hy.real(x, bits)
        kw = dict(fp_type=hy.real, prec=bits, tol=hy.real(tol, bits), compact_mode=True)
        state0 = np.array([conv(x) for x in ident])
        pars = np.array([hy.real(x, bits) for x in prob.pars()])
        t_end_v = hy.real(t_end, bits)
        to_str = lambda x: str(x)
    t0 = time.perf_counter()
    ta = hy.taylor_adaptive(eqs, state0, pars=pars, **kw)
    t_compile = time.perf_counter() - t0
    best = math.inf
    for _ in range(repeat):
        ta.time = conv(0.0) if prob.bits != 53 else 0.0
        ta.state[:] = state0
        t0 = time.perf_counter()
        res = ta.propagate_until(t_end_v)
        best = min(best, time.perf_counter() - t0)
    outcome, steps = res[0], res[3]
    return {
        "name": label,
        "integrates": "sysQ, columns Qe1, Qe3 (6 components)" if columns else "sysQ, 9 components",
        "bits": prob.bits,
        "tol": float(tol),
        "order": int(ta.order),
        "steps": int(steps),
        "seconds": best,
        "compile_seconds": t_compile,
        "outcome": str(outcome),
        "t_end": float(t_end),
        "q": [to_str(x) for x in (q_from_columns(list(ta.state)) if columns else ta.state)],
    }


def run_mpmath(prob, t_end, dps, label):
    try:
        import mpmath
    except ImportError as e:
        return {"name": label, "skipped": f"mpmath not importable ({e})"}
    ctx = mpmath.mp.clone()
    ctx.dps = dps
    a, s, c = (ctx.mpf(x) for x in (prob.a, prob.sin_psi, prob.cos_psi))
    P = [[ctx.mpf(x) for x in row] for row in prob.p]

    def F(_t, y):
        Q = [[y[3 * i + j] for j in range(3)] for i in range(3)]
        qb = [s * Q[i][0] + c * Q[i][2] for i in range(3)]
        w = [a * Q[i][2] - (P[i][0] * qb[0] + P[i][1] * qb[1] + P[i][2] * qb[2]) for i in range(3)]
        out = []
        for i in range(3):
            y_, z_ = (i + 1) % 3, (i + 2) % 3
            for j in range(3):
                out.append(w[y_] * Q[z_][j] - w[z_] * Q[y_][j])
        return out

    y0 = [ctx.mpf(1) if i == j else ctx.mpf(0) for i in range(3) for j in range(3)]
    t0 = time.perf_counter()
    f = ctx.odefun(F, 0, y0)
    q = f(ctx.mpf(t_end))
    secs = time.perf_counter() - t0
    return {
        "name": label,
        "integrates": "sysQ, 9 components",
        "bits": int(ctx.prec),
        "tol": float(ctx.eps),
        "order": None,
        "steps": None,
        "seconds": secs,
        "t_end": float(t_end),
        "q": [ctx.nstr(x, dps + 5, strip_zeros=False, min_fixed=0, max_fixed=0) for x in q],
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--params", help="JSON written by the Rust bench (problem at each precision)")
    ap.add_argument("--out", help="write the JSON lines here instead of stdout")
    ap.add_argument("--a", type=float, default=1e-3)
    ap.add_argument("--psi", type=float, default=0.2)
    ap.add_argument("--t-end", type=float, default=2e4)
    ap.add_argument("--t-short", type=float, default=10.0, help="span for mpmath")
    ap.add_argument("--bits", default="128,256", help="MPFR precisions for heyoka")
    ap.add_argument("--ref-bits", type=int, default=0, help="also run heyoka at this precision, last (cross-check of the reference)")
    ap.add_argument("--repeat", type=int, default=5, help="runs of heyoka f64 (best time)")
    ap.add_argument("--repeat-mp", type=int, default=1, help="runs of heyoka MPFR (best time)")
    ap.add_argument("--mpmath-dps", type=int, default=30)
    ap.add_argument("--no-mpmath", action="store_true")
    args = ap.parse_args()

    out = open(args.out, "w") if args.out else sys.stdout

    def emit(obj):
        out.write(json.dumps(obj) + "\n")
        out.flush()

    bits_list = [int(b) for b in args.bits.split(",") if b]
    mp_bits = mpmath_bits(args.mpmath_dps)
    problems = {}
    t_end, t_short = args.t_end, args.t_short
    if args.params:
        with open(args.params) as f:
            prm = json.load(f)
        t_end, t_short = prm["t_end"], prm["t_short"]
        for key, pr in prm["problems"].items():
            problems[int(key)] = Problem(int(key), pr["a"], pr["sin_psi"], pr["cos_psi"], pr["p"])
        for b, pr in sorted(problems.items()):
            if b != 53:
                emit({"name": f"P check at {b} bits", "p_max_diff_mpmath_vs_magswim": check_p_against_magswim(pr)})
    else:
        try:
            for b in sorted({53, mp_bits, *bits_list, *( [args.ref_bits] if args.ref_bits else [])}):
                problems[b] = problem_standalone(64 if b == 53 else b, args.a, args.psi)
                problems[b].bits = b
        except ImportError as e:
            emit({"name": "problem", "skipped": f"mpmath is needed to compute P ({e})"})
            return

    def prob_at(bits):
        if bits in problems:
            return problems[bits]
        return problems[min(b for b in problems if b >= bits)]

    emit(run_heyoka(prob_at(53), t_end, 1e-12, args.repeat, "heyoka f64"))
    emit(run_heyoka(prob_at(53), t_end, 1e-12, args.repeat, "heyoka f64, 6 components", columns=True))
    for b in bits_list:
        emit(run_heyoka(prob_at(b), t_end, 64.0 * 2.0 ** (-b), args.repeat_mp, f"heyoka mpfr {b}"))
        emit(run_heyoka(prob_at(b), t_end, 64.0 * 2.0 ** (-b), args.repeat_mp, f"heyoka mpfr {b}, 6 components", columns=True))
    if not args.no_mpmath:
        emit(run_mpmath(prob_at(mp_bits), t_short, args.mpmath_dps, f"mpmath odefun {args.mpmath_dps} digits"))
    if args.ref_bits:
        emit(run_heyoka(prob_at(args.ref_bits), t_end, 64.0 * 2.0 ** (-args.ref_bits), 1, f"heyoka mpfr {args.ref_bits} (reference check)"))


def mpmath_bits(dps):
    """mpmath's working precision in bits for `dps` digits."""
    try:
        import mpmath

        ctx = mpmath.mp.clone()
        ctx.dps = dps
        return int(ctx.prec)
    except ImportError:
        return int(dps * 3.33) + 4


if __name__ == "__main__":
    main()
