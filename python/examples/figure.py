"""Three views of the paper's results from Python, in one figure:

1. the moment seen in the magnetic frame, Qᵀm, at small ψ: the simulated
   curve and the first-order circle (smallpsi-m mag), corrected centre and
   radius;
2. the SO(3) period against the low-a formula (periodlowa) as a sweeps
   down: the relative error falls like a;
3. the verdict map of a small survey: claims × random swimmers.

Usage:  python python/examples/figure.py [OUT.png] [--swimmers N]
(needs matplotlib and pandas: pip install matplotlib pandas).
"""

import argparse
import os
import tempfile
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402

import magswim  # noqa: E402

VERDICT_COLOURS = {
    "proved": "#1b7837",
    "confirmed": "#7fbf7b",
    "not-applicable": "#d9d9d9",
    "inconclusive": "#fdb863",
    "refuted": "#d6604d",
}


def circle_panel(ax, helix):
    psi = 0.1
    for a, colour in [(0.3, "C0"), (1.0, "C1"), (3.0, "C2")]:
        period = 2 * np.pi / a
        tr = magswim.simulate(helix, a, psi, 120.0 + period, t_eval=np.linspace(120.0, 120.0 + period, 300))
        m = tr.moment_in_magnetic_frame(helix)
        ax.plot(m[:, 0], m[:, 1], color=colour, lw=2, label=f"a = {a:g}: simulated")
        cx, cy, r = magswim.small_psi_circle(helix, a, psi)
        th = np.linspace(0, 2 * np.pi, 200)
        ax.plot(cx + r * np.cos(th), cy + r * np.sin(th), "k--", lw=0.8)
        ax.plot([cx], [cy], "k+", ms=6)
    ax.plot([], [], "k--", lw=0.8, label="first-order circle")
    ax.set_aspect("equal")
    ax.set_xlabel("(Qᵀm)₁")
    ax.set_ylabel("(Qᵀm)₂")
    ax.set_title(f"Qᵀm in the magnetic frame, ψ = {psi}")
    ax.legend(fontsize=7, loc="best")


def period_panel(ax, helix):
    psi = 0.2
    a_values = np.geomspace(1e-3, 0.3, 9)
    err = []
    for a in a_values:
        t = magswim.period(helix, float(a), psi).period
        err.append(abs(magswim.period_formula(helix, float(a), psi) / t - 1))
    claimed = next(c for c in magswim.claims() if c["id"] == "low-a/period")["kind"]["order"]
    slope = np.polyfit(np.log(a_values[:4]), np.log(err[:4]), 1)[0]
    ax.loglog(a_values, err, "o-", label=f"|T_formula / T − 1|; slope {slope:.2f} at the smallest a")
    ax.loglog(a_values, err[0] * (a_values / a_values[0]) ** claimed, "k:", label=f"claimed order {claimed:g}: ∝ a^{claimed:g}")
    ax.set_xlabel("Mason number a")
    ax.set_ylabel("relative error of (periodlowa)")
    ax.set_title(f"period sweep against the formula, ψ = {psi}")
    ax.legend(fontsize=7)


def survey_panel(ax, swimmers):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "survey.jsonl")
        magswim.survey(swimmers, path, seed=2019, only="swimmer/,low-a/period,low-a/lambda,small-psi/circle", quick=True)
        df = magswim.read_survey(path)
    claims = list(dict.fromkeys(df["claim"]))
    names = list(VERDICT_COLOURS)
    grid = np.full((len(claims), swimmers), np.nan)
    for row in df.itertuples():
        grid[claims.index(row.claim), row.job] = names.index(row.verdict)
    ax.imshow(grid, cmap=ListedColormap(list(VERDICT_COLOURS.values())), vmin=-0.5, vmax=len(names) - 0.5, aspect="auto", interpolation="nearest")
    ax.set_yticks(range(len(claims)))
    ax.set_yticklabels(claims, fontsize=6)
    ax.set_xlabel("random swimmer (seed 2019)")
    ax.set_title("survey verdicts (quick studies)")
    for name, colour in VERDICT_COLOURS.items():
        ax.plot([], [], "s", color=colour, label=name)
    ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.0, 1.0))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out", nargs="?", default="magswim-python.png")
    p.add_argument("--swimmers", type=int, default=8)
    args = p.parse_args()
    helix = magswim.Swimmer.load("paper-helix")
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6), gridspec_kw={"width_ratios": [1, 1, 1.25]})
    for name, panel in [("circle", lambda: circle_panel(axes[0], helix)), ("periods", lambda: period_panel(axes[1], helix)), ("survey", lambda: survey_panel(axes[2], args.swimmers))]:
        start = time.monotonic()
        panel()
        print(f"{name}: {time.monotonic() - start:.1f} s")
    fig.suptitle(f"magswim {magswim.__version__} from Python: paper helix (σ₁ = {helix.sigma1:.4f}, σ₂ = {helix.sigma2:.4f}, ι = {helix.iota:.4f})", fontsize=10)
    fig.tight_layout()
    fig.savefig(args.out, dpi=90)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
