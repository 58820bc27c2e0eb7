# SPDX-License-Identifier: Apache-2.0
"""Figures printed with no more digits than their interval supports.

A figure's last printed digit is the first significant digit of its interval's narrower side
(two digits where that starts with a 1, so that 0.14 is not printed as 0.1), and the interval's
ends are printed to the same place: 0.487 with [0.452, 0.512] prints as "0.49 [0.45, 0.51]",
1.234e5 with [0.9e5, 1.61e5] as "1.2e5 [0.9e5, 1.6e5]". Never more than MAX_FIGURES
significant figures; a figure without an interval gets DEFAULT_FIGURES and says so where it is
printed.
"""
import math

MAX_FIGURES = 4
DEFAULT_FIGURES = 3
# Magnitudes printed in scientific notation (triangle and pixel counts).
SCIENTIFIC_FROM = 1e4


def _exponent(x):
    return math.floor(math.log10(abs(x))) if x != 0 else 0


def place_of(value, lo, hi):
    """The decimal place (10^place) of the last digit the interval supports, or None when there
    is no interval to judge by."""
    if lo is None or hi is None:
        return None
    sides = [s for s in (value - lo, hi - value) if s > 0]
    if not sides:
        return None
    spread = min(sides)
    place = _exponent(spread)
    if spread / 10 ** place < 2 - 1e-9:  # 1e-9: 3.9 - 3.7 is 0.1999...
        place -= 1
    if value != 0:
        place = max(place, _exponent(value) - MAX_FIGURES + 1)
    return place


def _at_place(x, place, exponent=None):
    """x rounded to 10^place; with exponent, as mantissa e exponent."""
    if exponent is None:
        decimals = max(0, -place)
        text = f"{round(x, -place):.{decimals}f}"
        return text.lstrip("-") if float(text) == 0 else text
    decimals = max(0, exponent - place)
    return f"{round(x, -place) / 10 ** exponent:.{decimals}f}e{exponent}"


def _scientific(x):
    return x != 0 and abs(x) >= SCIENTIFIC_FROM


def figure(x, figures=DEFAULT_FIGURES):
    """x alone, to `figures` significant figures (1.23e5, 0.487, 12.3)."""
    if x == 0:
        return "0"
    if float(x).is_integer() and abs(x) < SCIENTIFIC_FROM:
        return str(int(x))
    place = _exponent(x) - figures + 1
    rounded = round(x, -place)
    if _scientific(rounded):
        return _at_place(rounded, place, _exponent(rounded))
    return _at_place(rounded, place)


def with_interval(value, lo, hi):
    """'value [lo, hi]' rounded to what the interval supports; 'value (no interval)' when lo
    and hi are None or equal to the value."""
    place = place_of(value, lo, hi)
    if place is None:
        return f"{figure(value)} (no interval)"
    rounded = round(value, -place)
    exponent = _exponent(rounded) if _scientific(rounded) else None

    def end(x):
        if x == 0:
            return "0"
        own = _exponent(x)
        if exponent is not None and abs(own - exponent) >= 2:
            # Orders of magnitude from the figure: its own exponent, to the same place.
            return _at_place(x, min(place, own), own if _scientific(x) else None)
        text = _at_place(x, place, exponent)
        # An end that rounds to nothing at the figure's place is printed on its own.
        return figure(x, 1) if float(text.split("e")[0]) == 0 else text
    return f"{_at_place(value, place, exponent)} [{end(lo)}, {end(hi)}]"


def value_text(value, lo, hi):
    """The figure alone, rounded as with_interval rounds it."""
    place = place_of(value, lo, hi)
    if place is None:
        return figure(value)
    rounded = round(value, -place)
    return _at_place(value, place, _exponent(rounded) if _scientific(rounded) else None)
