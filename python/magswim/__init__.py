r"""magswim from Python: the executable proof checks of *Asymptotic Dynamics
of Magnetic Micro-Swimmers* (P. Rüegg-Reymond and T. Lessinnes).

A rigid permanent magnet in Stokes flow, driven by a field rotating at Mason
number ``a`` on a cone of angle ``psi``, turns with angular velocity
ω = P B, P = M₂₂[m×]; its orientation Q ∈ SO(3) obeys

    dQ/dt = [(a Q e₃ − P Q b)×] Q,    b = (sin ψ, 0, cos ψ)        (sysQ)

Every function calls the Rust library functions that the ``magswim``
command of the same name calls; nothing is computed in Python.

* :class:`Swimmer` -- the body: ``Swimmer.load("paper-helix")``,
  ``Swimmer.from_file``, ``Swimmer.from_mobility``, ``Swimmer.from_drag``,
  ``Swimmer.from_helix``, ``Swimmer.from_ellipsoid``, ``Swimmer.random``.
* :func:`simulate` -- Q(t) as NumPy arrays; :func:`period` -- the SO(3) period;
  :func:`equilibria` -- the relative equilibria.
* :func:`check`, :func:`verify` -- the claims against integration, with
  verdicts; :func:`prove`, :func:`prove_orbit` -- the exact and the
  computer-assisted proofs.
* :func:`survey`, :func:`read_survey` -- claims over random swimmers, as a
  pandas DataFrame.

Long calls release the GIL, stop on Ctrl-C with :class:`KeyboardInterrupt`
(every integration checks about every 10 ms; the Stokes solver and the exact
proofs finish their current step first), and draw a progress bar with
``progress=True`` (tqdm when installed, else a line on stderr). Errors are
:class:`MagswimError` subclasses; bad input is also a :class:`ValueError`.

The integration budget of a call (``timeout`` seconds, ``max_steps`` per
integration) is process-wide, as in the command line: run one magswim call
at a time per process.
"""

from __future__ import annotations

import json
import math
import numbers
import sys
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Iterable, Optional, Sequence, Union

import numpy as np

from . import _core
from ._core import Swimmer
from ._errors import ClaimError, InputError, IntegrationError, MagswimError, SurveyError

__version__ = _core.__version__

#: Below this Mason number the f64 integrators of the claims and of
#: :func:`period` are Radau IIA (the stiff regime).
STIFF_A_MAX: float = _core.STIFF_A_MAX

__all__ = [
    "Swimmer",
    "Trajectory",
    "Period",
    "Report",
    "Record",
    "simulate",
    "period",
    "period_formula",
    "small_psi_circle",
    "claims",
    "check",
    "verify",
    "prove",
    "prove_orbit",
    "equilibria",
    "survey",
    "read_survey",
    "MagswimError",
    "InputError",
    "IntegrationError",
    "ClaimError",
    "SurveyError",
    "STIFF_A_MAX",
]

Number = Union[float, int, str]
Progress = Union[bool, Callable[[int, int, str], Any], None]


# ------------------------------------------------------------------ helpers


def _decimal(x: Any, what: str) -> str:
    """A number as the decimal text the core reads (a float by its shortest
    round-trip repr, a string as typed, so that MPFR reads every digit)."""
    if isinstance(x, bool):
        raise InputError(f"{what} must be a number, got {x!r}")
    if isinstance(x, str):
        text = x.strip()
    elif isinstance(x, numbers.Integral):
        text = str(int(x))
    elif isinstance(x, numbers.Real):
        text = repr(float(x))
    else:
        raise InputError(f"{what} must be a number or a decimal string, got {type(x).__name__}")
    try:
        ok = math.isfinite(float(text))
    except ValueError:
        ok = False
    if not ok:
        raise InputError(f"{what} = {x!r} is not a finite number; give a decimal number, e.g. 0.05 or 2.5e-3")
    return text


def _float(x: Any, what: str) -> float:
    return float(_decimal(x, what))


class _Bar:
    """``progress=True``: tqdm (tqdm.auto, so a notebook gets its widget) when
    installed, else one line on stderr rewritten in place."""

    def __init__(self, desc: str):
        self.desc = desc
        self.start = time.monotonic()
        self.bar = None
        try:
            from tqdm.auto import tqdm  # type: ignore

            self.bar = tqdm(desc=desc, total=None, leave=False)
        except ImportError:
            pass

    def __call__(self, done: int, total: int, message: str) -> None:
        if self.bar is not None:
            if total and self.bar.total != total:
                self.bar.total = total
            self.bar.n = done
            self.bar.set_postfix_str(message[:60], refresh=False)
            self.bar.refresh()
            return
        elapsed = time.monotonic() - self.start
        what = f"{done}/{total}" if total else f"{elapsed:.0f} s"
        sys.stderr.write(f"\r{self.desc}: {what} {message[:60]:<60}")
        sys.stderr.flush()

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
        else:
            sys.stderr.write("\r" + " " * (len(self.desc) + 80) + "\r")
            sys.stderr.flush()


def _with_progress(progress: Progress, desc: str, call: Callable[[Any], Any]) -> Any:
    if progress is True:
        bar = _Bar(desc)
        try:
            return call(bar)
        finally:
            bar.close()
    if progress is False or progress is None:
        return call(None)
    if callable(progress):
        return call(progress)
    raise InputError(f"progress must be True, False or a callable (done, total, message), got {progress!r}")


class Record(dict):
    """A result as the command line's JSON gives it: a dict whose keys are
    also attributes (``r.verdict`` is ``r["verdict"]``)."""

    def __getattr__(self, name: str) -> Any:
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None

    def __dir__(self) -> Iterable[str]:
        return list(super().__dir__()) + [k for k in self if isinstance(k, str)]


def _records(obj: Any) -> Any:
    if isinstance(obj, dict):
        return Record({k: _records(v) for k, v in obj.items()})
    if isinstance(obj, list):
        return [_records(v) for v in obj]
    return obj


def _json(text: str) -> Any:
    return _records(json.loads(text))


# ------------------------------------------------------------------ simulate


@dataclass(frozen=True)
class Trajectory:
    r"""Samples of Q(t), the solution of (sysQ) from Q(0) = q0.

    ``t`` is a float64 array of shape (n,), ``Q`` a float64 array of shape
    (n, 3, 3) (``Q[k]`` is Q(t[k])). At MPFR precision the values are also
    given exactly as computed, as decimal strings with ``digits``
    significant digits (⌊bits·log₁₀2⌋): ``t_decimal`` of shape (n,) and
    ``Q_decimal`` of shape (n, 3, 3), NumPy arrays of ``str``; pass them to
    ``mpmath.mpf`` or ``decimal.Decimal`` for arithmetic beyond float64.
    (Strings, not mpmath numbers, so that the package needs NumPy only.)
    """

    t: np.ndarray
    Q: np.ndarray
    method: str
    rhs_evaluations: int
    accepted_steps: int
    rejected_steps: int
    t_decimal: Optional[np.ndarray] = None
    Q_decimal: Optional[np.ndarray] = None
    digits: Optional[int] = None

    def __len__(self) -> int:
        return len(self.t)

    def moment_in_magnetic_frame(self, swimmer: Swimmer) -> np.ndarray:
        """Qᵀm at every sample, shape (n, 3): the moment seen in the frame
        that turns with the field (smallpsi-m mag)."""
        return np.einsum("nji,j->ni", self.Q, swimmer.moment)


def simulate(
    swimmer: Swimmer,
    a: Number,
    psi: Number,
    t_end: Number,
    *,
    t_eval: Optional[Sequence[Number]] = None,
    method: str = "taylor",
    tol: float = 1e-12,
    precision: Optional[int] = None,
    q0: Optional[Any] = None,
    timeout: Optional[float] = 600.0,
    max_steps: Optional[int] = None,
    progress: Progress = False,
    interruptible: bool = True,
) -> Trajectory:
    r"""Integrates (sysQ), dQ/dt = [(a Q e₃ − P Q b)×] Q, b = (sin ψ, 0, cos ψ),
    on the columns Q e₁, Q e₃ from Q(0) = q0 (default I) to t = ``t_end``.

    Without ``t_eval`` every accepted step is a sample (and t = 0); with it,
    Q at those times (strictly increasing, in [0, t_end]) by the method's
    dense output.

    ``method``: ``"taylor"`` (the Taylor method, f64), ``"dop853"`` or
    ``"radau"`` (Radau IIA, for the stiff regime a < ``STIFF_A_MAX``), each
    with relative and absolute tolerance ``tol``. ``precision`` (bits > 53)
    runs the Taylor method in MPFR at that precision, tolerance 64·2^(−bits)
    (``tol`` is then not used), and fills ``Trajectory.t_decimal`` and
    ``Trajectory.Q_decimal``.

    ``q0``: a rotation, (3, 3), or a quaternion (q₁, q₂, q₃, q₄).
    ``timeout`` (seconds, ``None`` for none) and ``max_steps`` bound the
    integration; past them :class:`IntegrationError`.

    ``interruptible=False`` runs the integration on the calling thread (the
    GIL still released): it saves the worker thread's start, most of the cost
    of a short call, but Ctrl-C and ``progress`` then wait for its end. For
    loops over many short simulations.
    """
    q0_text = None
    if q0 is not None:
        arr = np.asarray(q0, dtype=float)
        if arr.shape not in ((3, 3), (4,)):
            raise InputError(f"q0 must be a (3, 3) rotation or a quaternion of 4 numbers, got shape {arr.shape}")
        q0_text = ",".join(repr(float(x)) for x in arr.ravel())
    te = None if t_eval is None else [_decimal(x, "t_eval entry") for x in np.asarray(t_eval, dtype=object).ravel()]
    d = _with_progress(
        progress,
        "simulate",
        lambda cb: _core.simulate(
            swimmer,
            _decimal(a, "a"),
            _decimal(psi, "psi"),
            _decimal(t_end, "t_end"),
            t_eval=te,
            method=method,
            tol=float(tol),
            precision=precision,
            q0=q0_text,
            timeout=timeout,
            max_steps=max_steps,
            progress=cb,
            interruptible=interruptible,
        ),
    )
    extra = {}
    if "t_decimal" in d:
        extra = dict(
            t_decimal=np.asarray(d["t_decimal"], dtype=str),
            Q_decimal=np.asarray(d["Q_decimal"], dtype=str).reshape(len(d["t_decimal"]), 3, 3),
            digits=d["digits"],
        )
    return Trajectory(
        t=d["t"],
        Q=d["Q"],
        method=d["method"],
        rhs_evaluations=d["rhs_evaluations"],
        accepted_steps=d["accepted_steps"],
        rejected_steps=d["rejected_steps"],
        **extra,
    )


# ------------------------------------------------------------------ period


@dataclass(frozen=True)
class Period:
    """A measured SO(3) period (``float(p)`` is its value).

    ``error_estimate`` is the spread of successive periods (f64), or, at MPFR
    precision, the difference from the same computation at 64 more bits;
    ``decimal`` the value with its ``correct_digits`` confirmed digits.
    """

    period: float
    decimal: str
    error_estimate: float
    correct_digits: Optional[int]
    method: str
    rhs_evaluations: int
    accepted_steps: int
    rejected_steps: int
    swimmer: str

    def __float__(self) -> float:
        return self.period


def period(
    swimmer: Swimmer,
    a: Number,
    psi: Number,
    *,
    precision: Optional[int] = None,
    transient: Optional[float] = None,
    max_time: Optional[float] = None,
    timeout: Optional[float] = 600.0,
    max_steps: Optional[int] = None,
    progress: Progress = False,
) -> Period:
    r"""The SO(3) period T of the motion at (a, ψ) from Q(0) = I
    (``magswim period``): the time between two closing crossings of a
    Poincaré section after the transient (by default the relaxation time to
    the working precision).

    In f64 (``precision=None``) by DOP853 at 10⁻¹², or Radau IIA below
    a = ``STIFF_A_MAX``; at ``precision`` bits by the Taylor method in MPFR,
    the digits confirmed at 64 more bits. At small a compare with the
    low-a formula (periodlowa), :func:`period_formula`.
    """
    d = _with_progress(
        progress,
        "period",
        lambda cb: _core.period(
            swimmer,
            _decimal(a, "a"),
            _decimal(psi, "psi"),
            precision=precision,
            transient=transient,
            max_time=max_time,
            timeout=timeout,
            max_steps=max_steps,
            progress=cb,
        ),
    )
    return Period(**d)


def period_formula(swimmer: Swimmer, a: float, psi: float) -> float:
    r"""The paper's low-a period (periodlowa) at (a, ψ) as printed,

        T = 2π cos ι / (a √(cos(ι + ψ) cos(ι − ψ))),

    as the claim ``low-a/period`` encodes it (NaN inside the band
    [π/2 − ι, π/2 + ι] of relative equilibria, where it has no real value)."""
    return _core.period_formula(swimmer, _float(a, "a"), _float(psi, "psi"))


def small_psi_circle(swimmer: Swimmer, a: float, psi: float, *, corrected: bool = True) -> tuple:
    r"""The first-order circle of Qᵀm at small ε = sin ψ (smallpsi-m mag):
    ``(cx, cy, r)``, its centre's (x, y) in the magnetic frame and its radius
    (the centre's z is ς = sign cos ψ). ``corrected=False`` gives the
    formulas as printed,

        r = ε a √(c₀ + c₁a + c₂a² + c₃a³ + c₄a⁴) / (2 det(a²I + A²)),

    ``corrected=True`` the corrected ones, r = ε a √c₄ / (2 √det(a²I + A²))
    (see ``magswim errata``)."""
    return _core.small_psi_circle(swimmer, _float(a, "a"), _float(psi, "psi"), corrected=corrected)


# ------------------------------------------------------------------ claims


def claims() -> list:
    """The claims (``magswim claims``): id, label, statement, kind, ..."""
    return _json(_core.claims_json())


def check(
    claim: str,
    swimmer: Swimmer,
    a: float,
    psi: float,
    *,
    eps: Optional[float] = None,
    precision: Optional[int] = None,
    timeout: Optional[float] = 600.0,
    max_steps: Optional[int] = None,
    progress: Progress = False,
) -> Record:
    """One claim at one point (``magswim check CLAIM --a A --psi PSI``): its
    local study, the predicted and measured values, the errors and the
    verdict, as the command's ``--format json`` gives them.

    ``precision`` starts the accuracy ladder at that many bits (128, 192 or
    256: the MPFR rungs)."""
    text = _with_progress(
        progress,
        claim,
        lambda cb: _core.check(
            claim,
            swimmer,
            _float(a, "a"),
            _float(psi, "psi"),
            eps=None if eps is None else _float(eps, "eps"),
            precision=precision,
            timeout=timeout,
            max_steps=max_steps,
            progress=cb,
        ),
    )
    return _json(text)


VERDICTS = ("proved", "confirmed", "refuted", "contradiction", "inconclusive", "not-applicable")


@dataclass
class Report:
    """The verification report (``magswim verify``).

    ``claims`` holds one :class:`Record` per claim, in registry order, with
    the fields of ``magswim verify --format json`` (``claim``, ``label``,
    ``verdict``, ``reason``, ``claimed_order``, ``measured_order``,
    ``points``, ``power`` ...). ``str(report)`` is the command's table.
    """

    swimmer: Record
    quick: bool
    claims: list
    seconds: float
    table: str = field(repr=False)
    markdown: str = field(repr=False)
    power_table: str = field(repr=False)
    show_power: bool = field(default=False, repr=False)

    @property
    def verdicts(self) -> dict:
        """{claim id: verdict}."""
        return {c["claim"]: c["verdict"] for c in self.claims}

    @property
    def refuted(self) -> list:
        """The ids of the refuted claims."""
        return [c["claim"] for c in self.claims if c["verdict"] == "refuted"]

    def count(self, verdict: str) -> int:
        """How many claims have this verdict."""
        if verdict not in VERDICTS:
            raise InputError(f"verdict must be one of {', '.join(VERDICTS)}; got {verdict!r}")
        return sum(1 for c in self.claims if c["verdict"] == verdict)

    def __str__(self) -> str:
        return self.table + (self.power_table if self.show_power else "")

    def to_dict(self) -> dict:
        """The report as ``magswim verify --format json`` prints it."""
        return {"swimmer": self.swimmer, "quick": self.quick, "claims": self.claims, "seconds": self.seconds}

    def to_pandas(self):
        """One row per claim: its scalar fields (claim, label, verdict,
        reason, orders, errors, seconds, ...) and the power of its study
        (``power_smallest_relative_detected``). Needs pandas."""
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError("Report.to_pandas needs pandas: pip install pandas") from e
        rows = []
        for c in self.claims:
            row = {k: v for k, v in c.items() if not isinstance(v, (list, dict))}
            power = c.get("power")
            if isinstance(power, dict):
                for k, v in power.items():
                    if not isinstance(v, (list, dict)):
                        row[f"power_{k}"] = v
            row["points"] = len(c.get("points") or [])
            rows.append(row)
        df = pd.DataFrame(rows)
        return df.set_index("claim") if "claim" in df else df


def verify(
    swimmer: Swimmer,
    *,
    quick: bool = False,
    only: Optional[str] = None,
    power: bool = False,
    certify: bool = False,
    rerun_power: bool = False,
    timeout: Optional[float] = 3600.0,
    max_steps: Optional[int] = None,
    progress: Progress = False,
) -> Report:
    """Every claim's convergence study on ``swimmer`` (``magswim verify``):
    each claim measured against integration on a ladder of accuracies, its
    error fitted against its claimed order, and a verdict.

    ``quick``: the short studies; ``only``: the claims whose id starts with
    this; ``power``: ``str(report)`` also shows the power of every study
    (the JSON always carries it as ``power``); ``certify``: prove the period
    claims at their deciding points by validated integration;
    ``rerun_power``: re-run the quick study of each claim whose measurement
    uses the formula with each such use changed by ±1 % and flipped
    (``power["rerun"]`` of its claim; minutes on the guiding system). When
    ``timeout`` runs out the remaining points are ``inconclusive``.
    """
    text = _with_progress(
        progress,
        "verify",
        lambda cb: _core.verify(
            swimmer, quick=quick, only=only, certify=certify, rerun_power=rerun_power, timeout=timeout, max_steps=max_steps, progress=cb
        ),
    )
    d = _json(text)
    return Report(
        swimmer=d["swimmer"],
        quick=d["quick"],
        claims=d["claims"],
        seconds=d["seconds"],
        table=d["table"],
        markdown=d["markdown"],
        power_table=d["power_table"],
        show_power=power,
    )


def prove(claim: Optional[str] = None, *, progress: Progress = False) -> Record:
    """The exact proofs (``magswim prove [CLAIM]``): every step whose claim
    id starts with ``claim``, with its verdict (proved / refuted /
    inconclusive), the sizes of its polynomials and its time. Returns a
    record with ``steps`` and ``seconds``. The proofs run to their end once
    started (Ctrl-C is honoured when they finish)."""
    return _json(_with_progress(progress, "prove", lambda cb: _core.prove(claim, progress=cb)))


def prove_orbit(
    swimmer: Swimmer,
    a: Number,
    psi: Number,
    precision: int = 53,
    *,
    box_radius: Optional[float] = None,
    largest_box: bool = False,
    tight_multipliers: bool = False,
    max_steps: Optional[int] = None,
    progress: Progress = False,
) -> Record:
    """A computer-assisted proof of the periodic orbit at (a, ψ)
    (``magswim prove-orbit``): existence and uniqueness in a box of a
    section by a Krawczyk test on validated Taylor integration, an
    enclosure [period_lo, period_hi] of the minimal period and of the
    Floquet multipliers. ``proved`` says whether the proof succeeded (with
    ``reason`` when not); ``formula`` the proved relative error of the
    low-a period formula. With ``largest_box`` (always above 53 bits),
    uniqueness is then proved
    in boxes 10, 100, … times larger, one validated return each:
    ``uniqueness_radius`` is the largest proved, ``uniqueness_not_proved``
    the first that was not and why. With ``tight_multipliers`` (always
    above 53 bits), the multipliers are enclosed over the small box about
    the fixed point, one more validated return: discs of 3.7e-7 instead of
    2.7e-4 at a = 0.001, psi = 0.2 on the paper helix."""
    return _json(
        _with_progress(
            progress,
            "prove-orbit",
            lambda cb: _core.prove_orbit(
                swimmer, _decimal(a, "a"), _decimal(psi, "psi"), precision=precision, box_radius=box_radius, largest_box=largest_box, tight_multipliers=tight_multipliers, max_steps=max_steps, progress=cb
            ),
        )
    )


def equilibria(swimmer: Swimmer, a: float, psi: float) -> list:
    """All relative equilibria at (a, ψ) (``magswim equilibria``): Q* as a
    (3, 3) array, ``stable``, the eigenvalues (re, im) of the linearised
    flow, the residual |w(Q*)| and λ of section 3."""
    d = _json(_core.equilibria(swimmer, _float(a, "a"), _float(psi, "psi")))
    out = []
    for e, lam in zip(d["equilibria"], d["lambda"]):
        e = Record(e)
        e["Q"] = np.asarray(e["Q"], dtype=float)
        e["lambda"] = lam
        out.append(e)
    return out


# ------------------------------------------------------------------ surveys


def survey(
    swimmers: int,
    out: str,
    *,
    seed: int = 2019,
    only: Optional[str] = None,
    quick: bool = True,
    shard: str = "0/1",
    timeout: Optional[float] = None,
    progress: Progress = False,
) -> int:
    """Runs the claims (those whose id starts with one of the comma-separated
    prefixes ``only``) on swimmers 0 … ``swimmers`` − 1 of the random family
    ``seed`` (``magswim survey``), writing JSON Lines to ``out``; an existing
    file of the same survey and shard is resumed. Returns the number of
    swimmers run. Read the result with :func:`read_survey`."""
    return _with_progress(
        progress,
        "survey",
        lambda cb: _core.survey(swimmers, str(out), seed=seed, only=only, quick=quick, shard=shard, timeout=timeout, progress=cb),
    )


def read_survey(path: Union[str, Sequence[str]]):
    """A survey as a pandas DataFrame, one row per (swimmer, claim).

    JSON Lines (the output of ``magswim survey`` or of :func:`survey`, one
    file or the shards of one survey) are read and checked by the core as
    ``magswim survey report`` does (one survey, no duplicate, no partial
    row). A ``.parquet`` file (``magswim survey merge --out FILE.parquet``,
    built with the crate's ``parquet`` feature) is read by
    ``pandas.read_parquet``, which needs pyarrow or fastparquet.
    """
    import pandas as pd

    paths = [str(path)] if isinstance(path, (str, bytes)) or hasattr(path, "__fspath__") else [str(p) for p in path]
    if any(p.lower().endswith(".parquet") for p in paths):
        return pd.concat([pd.read_parquet(p) for p in paths], ignore_index=True)
    rows = json.loads(_core.read_survey_json(paths))
    return pd.DataFrame(rows)
