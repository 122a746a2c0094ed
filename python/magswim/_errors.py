"""The exceptions of magswim.

Every error of the Rust core reaches Python as one of these, with the core's
message (what is wrong and what to do):

* :class:`MagswimError` -- the base of all of them;
* :class:`InputError` -- bad input (a swimmer matrix, a, psi, a precision,
  a tolerance, an unknown claim ...); also a :class:`ValueError`;
* :class:`IntegrationError` -- an integration that did not finish (step or
  time budget, no period found, out of reach);
* :class:`ClaimError` -- a claim's measurement that did not complete, or a
  claim that does not apply at the point asked;
* :class:`SurveyError` -- a survey file that cannot be read, written or merged.

Ctrl-C during a call raises :class:`KeyboardInterrupt`.
"""


class MagswimError(Exception):
    """Base class of every magswim error."""


class InputError(MagswimError, ValueError):
    """Bad input: the message says what is wrong and what to give instead."""


class IntegrationError(MagswimError):
    """An integration that stopped before its end (budget, no period, non-finite state)."""


class ClaimError(MagswimError):
    """A claim's measurement that did not complete, or a claim outside its regime."""


class SurveyError(MagswimError):
    """A survey file that cannot be read, written or merged."""
