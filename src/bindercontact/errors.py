"""The errors and the warning every part of the library raises, in one place.

* :class:`ToleranceWarning`: a solver's error estimate exceeds its target ``tol``; the
  result is returned and flagged.
* :class:`ToleranceError`: raised instead of that warning where the caller asked for
  ``strict=True`` (:func:`bindercontact.reduced.normal.compliance_with_error`).
* :class:`ToleranceNotMet`: no model, FEM included, meets the requested bound ``rtol``
  against full elasticity at some element (:mod:`bindercontact.chooser`); a ValueError.
* :class:`FEMRequired`: some contacts need FEM (seconds each) and ``allow_fem`` was not
  set; a :class:`ToleranceNotMet`.

Bad input (a value out of its allowed range, a wrong type) raises ValueError or
TypeError with the name, the value and the allowed range (see
:mod:`bindercontact.conventions`).
"""


class ToleranceWarning(UserWarning):
    """A solver's error estimate exceeds its tolerance; the result is returned and flagged."""


class ToleranceError(RuntimeError):
    """Raised instead of :class:`ToleranceWarning` when ``strict=True``."""


class ToleranceNotMet(ValueError):
    """No model, FEM included, meets the requested tolerance at some element."""


class FEMRequired(ToleranceNotMet):
    """Some contacts need FEM (seconds each) and ``allow_fem`` was not set.

    ``count``: how many contacts; ``seconds``: the estimated FEM time for them
    (:data:`bindercontact.chooser.FEM_SECONDS` each); ``outside``: how many of them lie
    beyond each bound of the validated box, keyed by the bound (``"h0/a above 0.25"``,
    ``"G1/G2 above 100"``, ...).
    """

    def __init__(self, message: str, count: int, seconds: float, outside: dict):
        super().__init__(message)
        self.count, self.seconds, self.outside = count, seconds, outside
