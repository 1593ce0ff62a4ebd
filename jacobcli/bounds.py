"""Every number a user can give jacob, declared once: its kind, its range and one check.

A value reaches jacob from the command line (``--samples``), the environment
(``JACOB_SAMPLES``), ``jacob.toml`` / ``[tool.jacob]`` or a rule table
(``[tool.jacob.rules.J201]``). Each source parses its text with :func:`parse_number` and checks
it against the :class:`Bound` declared here with :meth:`Bound.check`, naming where the value
came from; so ``inf``, ``nan``, ``1e400``, a negative seed, ``1.5`` where an integer goes or
``"8"`` where a number goes are refused everywhere with the same words and the allowed range
(``jacob.toml: samples: expected an integer from 0 to 100000, got 1e400``), before the value
reaches ``int()``, a timer, ``setrlimit`` or numpy.

Nothing here imports more than the standard library.
"""

from __future__ import annotations

import math
import re
from typing import Any, NamedTuple

from jacobcli.errors import UsageError

_INT_TEXT = re.compile(r"[+-]?[0-9]+", re.ASCII)
_FLOAT_TEXT = re.compile(
    r"[+-]?(([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?|inf|infinity|nan)", re.ASCII | re.I
)


class BadValue(ValueError):
    """A value outside its bound; the message says what was expected, the caller adds where."""


def parse_int(value: Any) -> int:
    """An integer from an ``int`` or its plain decimal text (not ``1_0``, ``5.0``, ``true``)."""
    if isinstance(value, int) and not isinstance(value, bool):
        return value
    if isinstance(value, str) and _INT_TEXT.fullmatch(value.strip()):
        return int(value.strip())
    raise BadValue(f"expected an integer, got {_shown(value)}")


def parse_float(value: Any) -> float:
    """A float from an ``int``/``float`` or its plain text (``1e-6``, ``inf``; not ``1_0``)."""
    if isinstance(value, float):
        return value
    if isinstance(value, int) and not isinstance(value, bool):
        return float(value) if abs(value) < 2**1023 else math.inf
    if isinstance(value, str) and _FLOAT_TEXT.fullmatch(value.strip()):
        return float(value.strip())
    raise BadValue(f"expected a number, got {_shown(value)}")


def _shown(value: Any) -> str:
    if isinstance(value, float):
        return repr(value) if math.isfinite(value) else str(value)
    if isinstance(value, str):
        return repr(value[:40] + ("..." if len(value) > 40 else ""))
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int | list | dict | tuple):
        text = repr(value)
        return text if len(text) <= 40 else text[:37] + "..."
    return type(value).__name__


def _g(number: float) -> str:
    return f"{number:g}" if isinstance(number, float) else str(number)


class Bound(NamedTuple):
    """The values one setting accepts: an integer or a finite float in a range.

    Attributes:
        kind: ``int`` or ``float``.
        low: The smallest value (None: no lower end).
        high: The largest value (None: no upper end; a float must still be finite).
        low_open: ``low`` itself is refused (``> 0`` rather than ``>= 0``).
        off: A value accepted outside the range that turns the setting off (``0`` for
            "unlimited"), or None.
        unit: What the number counts, for the help text (``seconds``, ``MiB``).
    """

    kind: type
    low: float | None = None
    high: float | None = None
    low_open: bool = False
    off: float | None = None
    unit: str = ""

    def describe(self) -> str:
        """The accepted values in words: ``an integer from 0 to 100000``."""
        noun = "an integer" if self.kind is int else "a finite number"
        unit = f" {self.unit}" if self.unit else ""
        if self.low is not None and self.high is not None and not self.low_open:
            text = f"{noun} from {_g(self.low)} to {_g(self.high)}{unit}"
        elif self.low is not None and self.high is not None:
            text = f"{noun} > {_g(self.low)} and <= {_g(self.high)}{unit}"
        elif self.low is not None:
            text = f"{noun} {'>' if self.low_open else '>='} {_g(self.low)}{unit}"
        elif self.high is not None:
            text = f"{noun} <= {_g(self.high)}{unit}"
        else:
            text = noun
        return f"{_g(self.off)} (off) or {text}" if self.off is not None else text

    def convert(self, value: Any, *, text: bool = True) -> Any:
        """``value`` as this bound's kind, inside the range.

        ``text`` says whether the source writes numbers as text (the command line, the
        environment); a TOML string where a number goes is refused.

        Raises:
            BadValue: Not a number of this kind, not finite, or out of range; the message
                names the range (``expected a finite number > 0, got nan``).
        """
        try:
            if isinstance(value, str) and not text:
                raise BadValue(value)
            number: float = parse_int(value) if self.kind is int else parse_float(value)
        except BadValue:
            raise BadValue(f"expected {self.describe()}, got {_shown(value)}") from None
        if self.off is not None and number == self.off:
            return number
        inside = math.isfinite(number)
        if inside and self.low is not None:
            inside = number > self.low if self.low_open else number >= self.low
        if inside and self.high is not None:
            inside = number <= self.high
        if not inside:
            raise BadValue(f"expected {self.describe()}, got {_shown(number)}")
        return number

    def check(self, value: Any, source: str, *, text: bool = True) -> Any:
        """:meth:`convert`, with a failure naming ``source`` (``--samples``, ``JACOB_SEED``).

        Raises:
            jacobcli.errors.UsageError: The value is refused (exit 2).
        """
        try:
            return self.convert(value, text=text)
        except BadValue as error:
            raise UsageError(f"{source}: {error}") from None


MAX_SAMPLES = 100_000
"""The most random configurations a command draws: more is a typo (``-n 100000000``) that
would run for minutes and hold gigabytes; use ``--q-file`` for large batches (streamed)."""
MAX_SECONDS = 7 * 24 * 3600.0
"""The longest time limit: a week (``1e300`` seconds overflows timers and timestamps)."""
MAX_MEMORY_MIB = 16 * 1024 * 1024
"""The largest memory limit: 16 TiB (``1e20`` overflows ``setrlimit``)."""
MIN_MEMORY_LIMIT_MIB = 256
"""Below this, numpy and Pinocchio cannot even be imported (OpenBLAS then fails oddly)."""
MAX_JOBS = 1024
MAX_ITERATIONS = 100_000

SAMPLES = Bound(int, 0, MAX_SAMPLES)
POSITIVE_SAMPLES = Bound(int, 1, MAX_SAMPLES)
SEED = Bound(int, 0, 2**32 - 1)
JOBS = Bound(int, 1, MAX_JOBS)
ITERATIONS = Bound(int, 1, MAX_ITERATIONS)
SECONDS = Bound(float, 0, MAX_SECONDS, low_open=True, unit="seconds")
TIME_LIMIT = Bound(float, 0, MAX_SECONDS, low_open=True, off=0, unit="seconds")
MEMORY_LIMIT_MIB = Bound(int, MIN_MEMORY_LIMIT_MIB, MAX_MEMORY_MIB, off=0, unit="MiB")
NON_NEGATIVE = Bound(float, 0)
POSITIVE = Bound(float, 0, low_open=True)
FRACTION = Bound(float, 0, 1)
STEP = Bound(float, 0, 1, low_open=True)
"""A finite-difference step (rad or m)."""
RATIO = Bound(float, 1)
"""A factor between a value and its estimate, both ways (``10``: ten times or a tenth)."""

RULE_OPTIONS: dict[str, Bound] = {
    "samples": SAMPLES,
    "seed": SEED,
    "eps": STEP,
    "atol": NON_NEGATIVE,
    "rtol": NON_NEGATIVE,
    "tolerance": NON_NEGATIVE,
    "zero_tol": NON_NEGATIVE,
    "rank_tol": FRACTION,
    "threshold": NON_NEGATIVE,
    "margin": NON_NEGATIVE,
    "length_scale": NON_NEGATIVE,
    "factor": RATIO,
}
"""The bound of every numeric rule option, by name (``[tool.jacob.rules.J201] eps = 0`` is
refused here, not a J009 internal error when the rule runs)."""
