"""A constraint whose value at w0 would be a huge exact number is refused before it is evaluated (issue 11, F12).

``((x + 1)**2 + 1)**2 ...`` squared 26 times is 274 characters and about 40 million bits at x = 0; the solver
used to compute it exactly (minutes). Genuine systems are far below the bound.
"""

from pathlib import Path

import pytest

from symclosure.errors import LimitError
from symclosure.order2.systemfile import loads_system

ROOT = Path(__file__).resolve().parents[2]


def _tower(k: int) -> str:
    t = "x"
    for _ in range(k):
        t = f"({t} + 1)**2"
    return t


def _system(phi: str) -> str:
    return (f'[system]\nname = "tower"\nvariables = ["x", "y"]\n\n[[constraint]]\nname = "a"\nphi = "y*({phi} + 1)"\n\n'
            '[[constraint]]\nname = "b"\nphi = "-y"\n\n[[constraint]]\nname = "c"\nphi = "x"\n\n'
            '[[constraint]]\nname = "d"\nphi = "-x"\n\n[at]\nx = "0"\ny = "0"\n')


@pytest.mark.parametrize("k", [14, 26])
def test_a_squaring_tower_is_refused_naming_the_constraint_and_the_limit(k):
    with pytest.raises(LimitError, match=r"tower.toml: constraint\[0\]\.phi: evaluated at w0 it could make a number "
                                         r"of more than .* digits .*MAX_DIGITS"):
        loads_system(_system(_tower(k)), "tower.toml")


def test_a_short_tower_is_read():
    system = loads_system(_system(_tower(3)), "tower.toml")
    assert system.values() == (0, 0, 0, 0)


@pytest.mark.parametrize("name", sorted(p.name for p in (ROOT / "derivations" / "second_order").glob("*.toml")))
def test_every_second_order_derivation_is_within_the_bound(name):
    path = ROOT / "derivations" / "second_order" / name
    assert loads_system(path.read_text(), str(path)).variables
