"""The Python front against the command line and the core's invariants."""

import os
import signal
import threading
import time

import numpy as np
import pytest

import magswim
from magswim import ClaimError, InputError, IntegrationError, MagswimError, SurveyError, Swimmer


# ------------------------------------------------------------------ swimmer


def test_swimmer_properties_are_float64_arrays_of_the_right_shapes(helix):
    for name, shape in [("P", (3, 3)), ("m22", (3, 3)), ("mobility", (6, 6)), ("moment", (3,)), ("beta", (3, 3)), ("eta", (3, 3)), ("A", (2, 2))]:
        x = getattr(helix, name)
        assert isinstance(x, np.ndarray) and x.dtype == np.float64 and x.shape == shape, name
    assert helix.sigma1 > helix.sigma2 > 0
    assert 0 <= helix.iota < np.pi / 2 and 0 <= helix.zeta < 2 * np.pi
    # P = M₂₂[m×], and σ₁, σ₂ its non-zero singular values
    m = helix.moment
    cross = np.array([[0, -m[2], m[1]], [m[2], 0, -m[0]], [-m[1], m[0], 0]])
    assert np.allclose(helix.P, helix.m22 @ cross, atol=1e-15)
    s = np.linalg.svd(helix.P, compute_uv=False)
    assert np.allclose(s[:2], [helix.sigma1, helix.sigma2], rtol=1e-12) and abs(s[2]) < 1e-14
    assert np.allclose(helix.mobility[3:, 3:], helix.m22, atol=1e-15)


def test_swimmers_from_matrices_files_and_seeds(helix, tmp_path):
    again = Swimmer.from_mobility(helix.m22, helix.moment, name="m22")
    assert again.mobility is None
    assert abs(again.sigma1 - helix.sigma1) < 1e-12 and abs(again.zeta - helix.zeta) < 1e-10
    six = Swimmer.from_mobility(helix.mobility, helix.moment)
    assert np.allclose(six.P, helix.P, atol=1e-13)
    assert Swimmer.random(2019, 3) == Swimmer.random(2019, 3)
    assert Swimmer.random(2019, 3) != Swimmer.random(2019, 4)
    assert Swimmer.random(2019, 3).name == "survey-2019-3"
    f = tmp_path / "h.toml"
    f.write_text(helix.to_toml())
    assert Swimmer.from_file(f) == helix
    assert "paper-helix" in Swimmer.shipped()
    assert "σ₁" in repr(helix)


def test_the_stokes_solver_builds_a_swimmer():
    s = Swimmer.from_ellipsoid([1.0, 0.6, 0.4], moment=[0.0, 1.0, 0.0], points=600)
    assert s.mobility.shape == (6, 6) and s.sigma1 > s.sigma2 > 0


# ------------------------------------------------------------------ period


def test_the_period_at_small_a_is_the_command_lines(helix, cli):
    p = magswim.period(helix, 1e-3, 0.2)
    ref = cli("period", "--a", "1e-3", "--psi", "0.2")
    assert isinstance(p.period, float) and float(p) == p.period
    assert abs(p.period - ref["period"]) <= 1e-10 * ref["period"], (p.period, ref["period"])
    assert p.method == ref["method"] and p.error_estimate == pytest.approx(ref["error_estimate"], rel=1e-6)
    # and the low-a formula (periodlowa) is within its O(a) error
    assert abs(magswim.period_formula(helix, 1e-3, 0.2) / p.period - 1) < 1e-2


def test_the_period_at_mpfr_precision_confirms_its_digits(helix):
    p = magswim.period(helix, "0.3", "0.8", precision=80)
    f = magswim.period(helix, 0.3, 0.8)
    assert p.correct_digits >= 12 and p.method == "taylor-mpfr(80)"
    assert abs(float(p.decimal) - f.period) < 1e-8 * f.period


# ------------------------------------------------------------------ simulate


@pytest.mark.parametrize("method", ["taylor", "dop853", "radau"])
def test_q_stays_a_rotation_along_a_trajectory(helix, method):
    tol, t_end = 1e-11, 40.0
    tr = magswim.simulate(helix, 0.3, 0.8, t_end, method=method, tol=tol)
    n = len(tr)
    assert tr.t.dtype == np.float64 and tr.t.shape == (n,) and tr.Q.dtype == np.float64 and tr.Q.shape == (n, 3, 3)
    assert tr.t[0] == 0.0 and tr.t[-1] == t_end and np.all(np.diff(tr.t) > 0)
    assert np.array_equal(tr.Q[0], np.eye(3))
    # (sysQ) keeps Q on SO(3); the integrators drift off it by their own
    # error, at most about tol per unit time
    defect = np.abs(np.einsum("nji,njk->nik", tr.Q, tr.Q) - np.eye(3)).max()
    assert defect < 100 * tol * t_end, defect
    assert np.allclose(np.linalg.det(tr.Q), 1.0, atol=100 * tol * t_end)
    assert tr.accepted_steps == n - 1 and tr.method.startswith({"taylor": "taylor-f64", "dop853": "dop853", "radau": "radau5"}[method])


def test_simulate_on_the_calling_thread_is_the_same_integration(helix):
    a = magswim.simulate(helix, 0.3, 0.8, 5.0)
    b = magswim.simulate(helix, 0.3, 0.8, 5.0, interruptible=False)
    assert np.array_equal(a.t, b.t) and np.array_equal(a.Q, b.Q)
    _raises(IntegrationError, magswim.simulate, helix, 0.3, 0.8, 1e6, max_steps=10, interruptible=False, match="steps")


def test_simulate_at_the_sample_times_agrees_with_the_command_line(helix, cli):
    t_eval = np.linspace(0.0, 25.0, 11)
    tr = magswim.simulate(helix, 0.3, 0.8, 25.0, t_eval=t_eval, method="dop853", tol=1e-13)
    assert tr.Q.shape == (11, 3, 3) and np.array_equal(tr.t, t_eval)
    ref = cli("simulate", "--a", "0.3", "--psi", "0.8", "--t", "25")
    q_cli = np.array([[float(x) for x in row] for row in ref["Q"]])
    # the command line prints the digits that survive recomputation
    assert np.abs(tr.Q[-1] - q_cli).max() < max(ref["error_estimate"], 1e-12) * 10
    # dense output and integration to each time agree to the tolerance
    ends = magswim.simulate(helix, 0.3, 0.8, 12.5, method="dop853", tol=1e-13)
    assert np.abs(ends.Q[-1] - tr.Q[5]).max() < 1e-9


def test_simulate_in_mpfr_gives_decimal_strings(helix):
    tr = magswim.simulate(helix, "0.3", "0.8", "5", precision=128, t_eval=["0", "2.5", "5"])
    assert tr.Q_decimal.shape == (3, 3, 3) and tr.t_decimal.shape == (3,) and tr.digits == 38
    assert tr.t_decimal[1].startswith("2.5")
    assert np.allclose(tr.Q_decimal.astype(float), tr.Q, atol=1e-16, rtol=0)
    f = magswim.simulate(helix, 0.3, 0.8, 5.0, t_eval=[0.0, 2.5, 5.0], tol=1e-14)
    assert np.abs(f.Q - tr.Q).max() < 1e-11


def test_qt_m_runs_on_the_small_psi_circle(helix):
    a, psi = 1.0, 0.05
    tr = magswim.simulate(helix, a, psi, 200.0, t_eval=np.linspace(150.0, 200.0, 400))
    m = tr.moment_in_magnetic_frame(helix)
    cx, cy, r = magswim.small_psi_circle(helix, a, psi)
    dist = np.hypot(m[:, 0] - cx, m[:, 1] - cy)
    # first order in ε = sin ψ: the curve is the circle up to O(ε²)
    assert np.abs(dist - r).max() < 10 * np.sin(psi) ** 2


# ------------------------------------------------------------------ claims


def test_verify_quick_gives_the_verdicts_of_the_command_line(helix, cli):
    rep = magswim.verify(helix, quick=True)
    ref = cli("verify", "--quick")
    assert [c["claim"] for c in rep.claims] == [c["claim"] for c in ref["claims"]]
    assert rep.verdicts == {c["claim"]: c["verdict"] for c in ref["claims"]}
    assert rep.swimmer["sigma1"] == ref["swimmer"]["sigma1"] and rep.quick
    assert rep.refuted == [c["claim"] for c in ref["claims"] if c["verdict"] == "refuted"]
    assert sum(rep.count(v) for v in magswim.VERDICTS) == len(rep.claims)
    assert "magswim verification of `paper-helix`" in str(rep)
    pd = pytest.importorskip("pandas")
    df = rep.to_pandas()
    assert isinstance(df, pd.DataFrame) and len(df) == len(rep.claims)
    assert list(df["verdict"]) == [c["verdict"] for c in ref["claims"]]


def test_rerun_power_of_a_formula_dependent_claim(helix, cli):
    rep = magswim.verify(helix, quick=True, only="low-a/equilibrium", rerun_power=True)
    ref = cli("verify", "--quick", "--only", "low-a/equilibrium", "--rerun-power")
    (claim,) = [c for c in rep.claims if c["claim"] == "low-a/equilibrium"]
    runs = claim["power"]["rerun"]
    assert [r["factor"] for r in runs] == [1.01, 0.99, -1.0]
    assert all(r["verdict"] == "refuted" and r["as_required"] for r in runs)
    (same,) = [c for c in ref["claims"] if c["claim"] == "low-a/equilibrium"]
    assert [r["verdict"] for r in same["power"]["rerun"]] == [r["verdict"] for r in runs]
    assert "re-run (quick grid)" in rep.power_table


def test_check_one_claim(helix, cli):
    r = magswim.check("low-a/period", helix, 1e-3, 0.2)
    ref = cli("check", "low-a/period", "--a", "1e-3", "--psi", "0.2")
    assert r.verdict == ref["verdict"] and r.claim == "low-a/period"
    assert r.measured == ref["measured"] and r.predicted == ref["predicted"]
    ids = [c["id"] for c in magswim.claims()]
    assert "low-a/period" in ids


def test_equilibria_are_rotations(helix):
    eq = magswim.equilibria(helix, 1e-3, 1.5)
    assert eq and any(e.stable for e in eq)
    for e in eq:
        assert e.Q.shape == (3, 3) and np.allclose(e.Q.T @ e.Q, np.eye(3), atol=1e-10) and e.residual < 1e-9


def test_prove_and_prove_orbit(helix):
    steps = magswim.prove("low-a/lambda-ode").steps
    assert steps and all(s.verdict in ("proved", "refuted", "inconclusive") for s in steps)
    cert = magswim.prove_orbit(helix, "0.5", "0.8")
    assert cert.proved, cert
    # the enclosure is decimal text; the f64 period lies in it up to its own error
    t = magswim.period(helix, 0.5, 0.8)
    assert float(cert.period_lo) - 10 * t.error_estimate <= t.period <= float(cert.period_hi) + 10 * t.error_estimate
    # the largest box: uniqueness in a larger box, the same period enclosure
    big = magswim.prove_orbit(helix, "0.5", "0.8", largest_box=True)
    assert big.proved and big.uniqueness_radius > cert.uniqueness_radius, big
    assert (big.period_lo, big.period_hi) == (cert.period_lo, cert.period_hi)
    # tight multipliers: enclosed over the small box about the fixed point, no wider
    tight = magswim.prove_orbit(helix, "0.5", "0.8", tight_multipliers=True)
    assert tight.proved and (tight.period_lo, tight.period_hi) == (cert.period_lo, cert.period_hi)
    assert tight.steps > cert.steps and tight.stable == cert.stable


def test_survey_round_trip(tmp_path):
    pd = pytest.importorskip("pandas")
    out = tmp_path / "s.jsonl"
    assert magswim.survey(2, out, seed=7, only="swimmer/", quick=True) == 2
    assert magswim.survey(2, out, seed=7, only="swimmer/", quick=True) == 0  # resumed: nothing left
    df = magswim.read_survey(out)
    assert isinstance(df, pd.DataFrame) and set(df["job"]) == {0, 1}
    assert {"claim", "verdict", "seed"} <= set(df.columns) and (df["seed"] == 7).all()


# ------------------------------------------------------------------ errors


def _raises(cls, fn, *args, match=None, **kw):
    with pytest.raises(cls, match=match) as e:
        fn(*args, **kw)
    assert isinstance(e.value, MagswimError)
    return e.value


def test_bad_input_is_a_value_error_with_the_cores_message(helix, tmp_path):
    _raises(InputError, Swimmer.load, "no-such-swimmer", match="unknown swimmer")
    _raises(InputError, Swimmer.from_file, tmp_path / "missing.toml", match="cannot read swimmer file")
    bad = tmp_path / "bad.toml"
    bad.write_text("name = 1\n")
    _raises(InputError, Swimmer.from_file, bad)
    asym = helix.m22.copy()
    asym[0, 1] += 0.1
    _raises(InputError, Swimmer.from_mobility, asym, helix.moment, match="not symmetric")
    _raises(InputError, Swimmer.from_mobility, np.eye(2), [0, 0, 1], match="6×6")
    _raises(InputError, Swimmer.from_mobility, -np.eye(3), [0, 0, 1], match="positive definite")
    _raises(InputError, Swimmer.from_mobility, helix.m22, [0.0, 0.0, 0.0], match="zero")
    _raises(InputError, Swimmer.from_mobility, helix.m22, [0.0, 1.0], match="3 components")
    _raises(InputError, Swimmer.from_drag, np.eye(3), [0, 0, 1], match="6×6")
    _raises(InputError, Swimmer.from_helix, -1.0, 1.0, 4.0, 0.1, moment=[0, 1, 0])
    _raises(InputError, Swimmer.from_ellipsoid, [1.0, 0.0, 1.0], moment=[0, 1, 0])
    assert issubclass(InputError, ValueError)
    with pytest.raises(ValueError):
        magswim.period(helix, -1.0, 0.2)
    _raises(InputError, magswim.period, helix, -1.0, 0.2, match="Mason number")
    _raises(InputError, magswim.period, helix, 0.1, 4.0, match="cone angle")
    _raises(InputError, magswim.period, helix, "zz", 0.2, match="not a finite number")
    _raises(InputError, magswim.period, helix, float("nan"), 0.2, match="not a finite number")
    _raises(InputError, magswim.period, helix, 0.1, 0.2, precision=20, match="precision 20")
    _raises(InputError, magswim.period, helix, 0.1, 0.2, timeout=-1.0, match="timeout")
    _raises(InputError, magswim.period, helix, 0.1, 0.2, max_steps=0, match="max_steps")
    _raises(InputError, magswim.simulate, helix, 0.3, 0.8, 1.0, method="euler", match="method")
    _raises(InputError, magswim.simulate, helix, 0.3, 0.8, 1.0, tol=0.0, match="tolerance")
    _raises(InputError, magswim.simulate, helix, 0.3, 0.8, 1.0, tol=1e-30, match="below what")
    _raises(InputError, magswim.simulate, helix, 0.3, 0.8, -1.0, match="t_end")
    _raises(InputError, magswim.simulate, helix, 0.3, 0.8, 1.0, t_eval=[0.5, 0.2], match="increasing")
    _raises(InputError, magswim.simulate, helix, 0.3, 0.8, 1.0, t_eval=[2.0], match=r"\[0, t_end\]")
    _raises(InputError, magswim.simulate, helix, 0.3, 0.8, 1.0, q0=2 * np.eye(3), match="not a rotation")
    _raises(InputError, magswim.simulate, helix, 0.3, 0.8, 1.0, q0=np.eye(2), match="q0")
    _raises(InputError, magswim.simulate, helix, 0.3, 0.8, 1.0, precision=128, method="dop853", match="Taylor")
    _raises(InputError, magswim.simulate, helix, 0.3, 0.8, 1.0, progress="yes", match="progress")
    _raises(InputError, magswim.check, "no/such-claim", helix, 0.1, 0.2, match="unknown claim")
    _raises(InputError, magswim.check, "low-a/period", helix, 0.1, 0.2, precision=1000, match="53 … 256")
    _raises(InputError, magswim.verify, helix, only="zzz", match="no claim id")
    _raises(InputError, magswim.prove, "zzz", match="no proof step")
    _raises(InputError, magswim.prove_orbit, helix, "-1", "0.8", match="invalid input")
    _raises(InputError, magswim.survey, 0, tmp_path / "x.jsonl", match="at least 1")
    _raises(InputError, magswim.survey, 1, tmp_path / "x.parquet", match="JSON Lines")
    _raises(InputError, magswim.Report.count, magswim.verify(helix, quick=True, only="swimmer/"), "maybe", match="verdict")


def test_integration_and_survey_errors(helix, tmp_path):
    _raises(IntegrationError, magswim.period, helix, 0.3, 0.8, max_steps=10, match="steps")
    _raises(IntegrationError, magswim.simulate, helix, 0.3, 0.8, 1e6, timeout=0.05, match="time budget")
    _raises(IntegrationError, magswim.period, helix, 1e-3, 1.5, max_time=50.0, match="no period")
    _raises(SurveyError, magswim.read_survey, tmp_path / "none.jsonl")
    junk = tmp_path / "junk.jsonl"
    junk.write_text('{"not": "a row"}\n')
    _raises(SurveyError, magswim.read_survey, junk, match="not a valid row")
    # the budget of one call does not leak into the next
    assert len(magswim.simulate(helix, 0.3, 0.8, 10.0)) > 2


def test_a_claim_error_is_a_magswim_error():
    assert issubclass(ClaimError, MagswimError) and not issubclass(ClaimError, ValueError)


def test_ctrl_c_raises_keyboard_interrupt_and_the_next_call_runs(helix):
    # Python's own Ctrl-C handler, as in a terminal: a process started in the
    # background by a non-interactive shell inherits SIGINT ignored, and then
    # Python installs no handler
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
        start = time.monotonic()
        timer.start()
        with pytest.raises(KeyboardInterrupt):
            # one sample at the end: the run would take hours, its memory stays flat
            magswim.simulate(helix, 0.3, 0.8, 1e9, t_eval=[1e9], method="dop853", timeout=None)
        assert time.monotonic() - start < 2.0
    finally:
        signal.signal(signal.SIGINT, previous)
    assert len(magswim.simulate(helix, 0.3, 0.8, 10.0)) > 2


def test_a_progress_callback_is_called_and_its_exception_stops_the_call(helix):
    seen = []
    magswim.verify(helix, quick=True, only="low-a/period", progress=lambda d, t, m: seen.append((d, t)))
    assert seen and seen[-1][0] == seen[-1][1] >= 1

    def boom(done, total, message):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        magswim.simulate(helix, 0.3, 0.8, 1e9, t_eval=[1e9], method="dop853", timeout=None, progress=boom)


# ------------------------------------------------------------------ memory


def _rss_kib():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    pytest.skip("no /proc/self/status")


def test_no_leak_across_ten_thousand_calls(helix):
    def calls(n):
        for _ in range(n):
            tr = magswim.simulate(helix, 0.3, 0.8, 0.5)
            assert tr.Q.shape[1:] == (3, 3)
            magswim.simulate(helix, 0.3, 0.8, 0.5, interruptible=False)
            helix.P
            magswim.period_formula(helix, 1e-3, 0.2)

    calls(1000)
    before = _rss_kib()
    calls(10_000)
    grown = _rss_kib() - before
    # a leak of the arrays of one call (≥ 200 bytes) would be ≥ 2 MB
    assert grown < 2048, f"RSS grew by {grown} KiB over 10⁴ calls"
