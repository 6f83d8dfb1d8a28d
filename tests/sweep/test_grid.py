"""Exact grids and their one-line refusals (issue 13, bad input)."""

from fractions import Fraction

import pytest

from symclosure.errors import InputError, LimitError
from symclosure.limits import MAX_SWEEP_POINTS as MAX_POINTS
from symclosure.sweep.grid import Axis, Grid, check_memory, parse_vary


def test_points_are_exact_rationals_with_both_ends():
    ax = parse_vary("x_1=-1/3..1/3:3")
    assert ax.values() == [Fraction(-1, 3), Fraction(0), Fraction(1, 3)]
    assert all(type(v) is Fraction for v in ax.values())
    assert parse_vary("d=1e-3..0.25:2").values() == [Fraction(1, 1000), Fraction(1, 4)]


def test_units_of_angles():
    assert parse_vary("t=0..90deg:4").text(1) == "30 deg"
    assert parse_vary("t=-10deg..10deg:3").values() == [-10, 0, 10]
    assert parse_vary("t=tan_half:0..1/2:2").text(1) == "tan_half:1/2"


@pytest.mark.parametrize("item, message", [
    ("x=1..1:3", "--vary x=1..1:3: empty range (1..1)"),
    ("x=1..0:3", "--vary x=1..0:3: reversed range (1 > 0)"),
    ("x=0..1:0", "--vary x=0..1:0: N = 0"),
    ("x=0..1:1", "--vary x=0..1:1: N = 1 gives no step"),
    ("x=0..1:-2", "--vary x=0..1:-2: N = '-2'; expected a whole number"),
    ("x=0..1:2.5", "--vary x=0..1:2.5: N = '2.5'"),
    ("x=0..1", "--vary x=0..1: the number of points N is missing"),
    ("x=1e-3.5..1:3", "--vary x=1e-3.5..1:3: cannot read '1e-3.5' as an exact number"),
    ("x=0..sqrt(2):3", "--vary x=0..sqrt(2):3: bound 'sqrt(2)' is not rational"),
    ("x=0..1/0:3", "--vary x=0..1/0:3: '1/0' divides by zero"),
    ("x=0..y:3", "--vary x=0..y:3: "),
    ("x:0..1:3", "--vary x:0..1:3: expected NAME=A..B:N"),
    ("=0..1:3", "--vary =0..1:3: expected NAME=A..B:N"),
    ("t=0deg..1:3", "--vary t=0deg..1:3: give the unit once, after the upper bound"),
    ("t=tan_half:0..1deg:3", "--vary t=tan_half:0..1deg:3: tan_half bounds are tangents"),
])
def test_bad_axes_are_one_line(item, message):
    with pytest.raises(InputError) as e:
        parse_vary(item)
    assert str(e.value).startswith(message), str(e.value)
    assert "\n" not in str(e.value)


def test_too_many_points_say_what_would_be_needed():
    with pytest.raises(LimitError, match=r"--vary x=0..1:9999999999999: N = 9999999999999 points"):
        parse_vary("x=0..1:9999999999999")
    g = Grid(tuple(Axis(n, Fraction(0), Fraction(1), 100_000) for n in "ab"))
    with pytest.raises(LimitError, match=r"10,000,000,000 points; the limit is symclosure.limits.MAX_SWEEP_POINTS = 100,000,000 \(the table alone would "
                                         r"need about 10.0 TB\)"):
        check_memory(len(g))
    with pytest.raises(LimitError, match=r"would need about .* of memory for the table .* is free"):
        check_memory(MAX_POINTS)
    check_memory(10_000)  # fits


def test_grid_numbering_puts_parameters_outermost():
    a, w = Axis("u", Fraction(0), Fraction(1), 3), Axis("w", Fraction(1), Fraction(2), 2)
    g = Grid((a, w), frozenset({"w"}))
    assert [g.point(i) for i in (0, 1, 3)] == [{"u": 0, "w": 1}, {"u": Fraction(1, 2), "w": 1}, {"u": 0, "w": 2}]
    assert len(g) == 6 and len({tuple(g.point(i).values()) for i in range(6)}) == 6
    with pytest.raises(InputError, match="--vary u: given twice"):
        Grid((a, a))
