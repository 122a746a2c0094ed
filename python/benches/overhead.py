"""The cost of a Python call against the command line and the Rust API, on
the same work:

1. the SO(3) period at (a, ψ) = (10⁻³, 0.2) on the paper's helix
   (``magswim.period``, ``magswim period``, ``Sim::period``);
2. 10⁴ short simulations, t = 0.5 at (0.3, 0.8), Taylor f64 at 10⁻¹², Q after
   every step (``magswim.simulate``; the Rust loop; the command line, whose
   ``simulate`` also recomputes Q(T) at 10⁻¹⁵ to confirm the digits and pays
   a process start, timed on 200 runs).

Usage (from the repository root, after ``pip install ./python``):
    python python/benches/overhead.py [--magswim target/debug/magswim]
The Rust half is ``cargo run -p magswim-python --example rust_api`` (built
here in the wheel's profile, dev).
"""

import argparse
import json
import os
import subprocess
import time

import magswim

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def best_of(n, fn):
    best = float("inf")
    for _ in range(n):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--magswim", default=os.path.join(ROOT, "target", "debug", "magswim"))
    p.add_argument("--cli-runs", type=int, default=200)
    args = p.parse_args()
    helix = magswim.Swimmer.load("paper-helix")

    subprocess.run(["cargo", "build", "--quiet", "-p", "magswim-python", "--example", "rust_api"], cwd=ROOT, check=True)
    rust = json.loads(subprocess.run([os.path.join(ROOT, "target", "debug", "examples", "rust_api")], capture_output=True, text=True, check=True).stdout)

    py_period = best_of(3, lambda: magswim.period(helix, 1e-3, 0.2))
    cli_period = best_of(3, lambda: subprocess.run([args.magswim, "--quiet", "period", "--a", "1e-3", "--psi", "0.2", "--format", "json"], capture_output=True, check=True))

    n = 10_000
    start = time.perf_counter()
    for _ in range(n):
        magswim.simulate(helix, 0.3, 0.8, 0.5)
    py_sims = time.perf_counter() - start
    start = time.perf_counter()
    for _ in range(n):
        magswim.simulate(helix, 0.3, 0.8, 0.5, interruptible=False)
    py_inline = time.perf_counter() - start
    start = time.perf_counter()
    for _ in range(args.cli_runs):
        subprocess.run([args.magswim, "--quiet", "simulate", "--a", "0.3", "--psi", "0.8", "--t", "0.5", "--format", "json"], capture_output=True, check=True)
    cli_sim = (time.perf_counter() - start) / args.cli_runs

    us = 1e6
    print("work                               Rust API        Python          command line")
    print(f"period at a = 1e-3, psi = 0.2      {rust['period_seconds'] * 1e3:9.1f} ms   {py_period * 1e3:9.1f} ms   {cli_period * 1e3:9.1f} ms")
    print(
        f"one short simulation (mean of {n})  {rust['simulations_seconds'] / n * us:7.1f} µs   {py_sims / n * us:9.1f} µs   {cli_sim * 1e3:9.2f} ms"
        f"  (the command line: mean of {args.cli_runs} runs, with its confirming second integration)"
    )
    print(f"one short simulation, interruptible=False: {py_inline / n * us:9.1f} µs (no worker thread)")
    print(f"Python overhead per short simulation: {(py_sims - rust['simulations_seconds']) / n * us:.1f} µs, interruptible=False {(py_inline - rust['simulations_seconds']) / n * us:.1f} µs")
    print(f"10⁴ short simulations: Rust {rust['simulations_seconds']:.2f} s, Python {py_sims:.2f} s, command line ≈ {cli_sim * n:.0f} s")


if __name__ == "__main__":
    main()
