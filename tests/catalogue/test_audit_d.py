"""audit_catalogue refuses an object dimension d outside 1 to 6, with the command line's message (issue 11).

d of eq. 54 is the dimension of the object's configuration space: at most the six motions of a rigid body.
The Python API accepted any d >= 1 while ``symclosure audit --d`` refused d > 6.
"""

from __future__ import annotations

import argparse

import pytest

from symclosure.catalogue import CATALOGUE_DIR, load_catalogue
from symclosure.catalogue.audit import MAX_OBJECT_DIMENSION, audit_catalogue, expected_dimension
from symclosure.catalogue.render import audit_command
from symclosure.cli import audit as audit_cli
from symclosure.errors import InputError

TABLE_I = CATALOGUE_DIR / "krut2010_table1.toml"
TAIL = ": expected an object dimension 1 to 6 (d of eq. 54: 6 spatial, 3 planar, fewer when only some object motions " \
       "are studied)"


@pytest.fixture(scope="module")
def table():
    return load_catalogue(TABLE_I)


@pytest.mark.parametrize("d", [1, 2, 3, 4, 5, 6])
def test_every_dimension_of_a_rigid_body_is_audited(table, d):
    assert audit_catalogue(table, ds=(d,)).ds == (d,)


@pytest.mark.parametrize("ds, shown", [((7,), "d = 7"), ((6, 0), "d = 0"), ((-3,), "d = -3"), ((True,), "d = True"),
                                       ((3.0,), "d = 3.0"), (("6",), "d = '6'"), ((10**40,), "d = 10000000000000000... "
                                                                                    "(41 characters)")])
def test_the_api_refuses_a_dimension_outside_1_to_6(table, ds, shown):
    with pytest.raises(InputError) as err:
        audit_catalogue(table, ds=ds)
    assert str(err.value) == shown + TAIL


def test_no_dimension_is_refused(table):
    with pytest.raises(InputError) as err:
        audit_catalogue(table, ds=())
    assert str(err.value) == "ds = ()" + TAIL + "; give at least one"


def test_the_api_message_is_the_command_lines(table):
    assert MAX_OBJECT_DIMENSION == audit_cli.MAX_D == 6
    parser = argparse.ArgumentParser()
    audit_cli.add_arguments(parser)
    for d in ("0", "7"):
        with pytest.raises(InputError) as cli:
            audit_cli.run(parser.parse_args([str(TABLE_I), "--d", d]))
        with pytest.raises(InputError) as render:  # the render module's own guard, reached without cli.run
            audit_command(parser.parse_args([str(TABLE_I), "--d", d]))
        with pytest.raises(InputError) as api:
            audit_catalogue(table, ds=(int(d),))
        assert str(cli.value) == str(render.value) == f"--d {d}" + TAIL
        assert str(api.value) == f"d = {d}" + TAIL == expected_dimension(f"d = {d}")
