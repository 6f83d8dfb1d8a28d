"""A --vary bound beyond a float's range is refused before any work (adversarial finding F10, issue 11).

The table carries each coordinate also as a float (NAME_float) for pictures; ``10**500`` used to certify every
point and then stop with an OverflowError (exit 70).
"""

import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest

from symclosure.errors import InputError
from symclosure.sweep.grid import parse_vary

FIG4 = Path(__file__).resolve().parents[2] / "derivations" / "fig4.toml"


@pytest.mark.parametrize("item", ["x_1=0..10**500:3", "x_1=-10**309..0:3", "theta_1_1=tan_half:0..10**500:2"])
def test_a_bound_beyond_float_range_is_refused(item):
    with pytest.raises(InputError, match=r"beyond the range of a float .*NAME_float"):
        parse_vary(item)


def test_a_large_bound_within_float_range_is_kept_exactly():
    axis = parse_vary("x_1=0..10**300:3")
    assert axis.values() == [Fraction(0), Fraction(10**300, 2), Fraction(10**300)]


def test_the_command_says_so_in_one_line(tmp_path):
    out = subprocess.run([sys.executable, "-m", "symclosure.cli", "sweep", str(FIG4), "--vary",
                          "theta_1_1=tan_half:0..10**500:2", "--workers", "1", "--no-margin", "--order", "1",
                          "-o", str(tmp_path / "t.csv")],
                         capture_output=True, text=True, stdin=subprocess.DEVNULL, timeout=300)
    assert out.returncode == 2
    assert out.stderr.count("\n") == 1 and "beyond the range of a float" in out.stderr
    assert not (tmp_path / "t.csv").exists()
