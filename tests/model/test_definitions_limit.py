"""[definitions] chained into one another are bounded before they are substituted (adversarial finding F3)."""

from pathlib import Path

import pytest

from symclosure import limits
from symclosure.errors import LimitError
from symclosure.model.modelfile import loads

FIG3D = (Path(__file__).resolve().parents[2] / "derivations" / "fig3d.toml").read_text()


def _chained(k):
    """Fig. 3d with l_1 = 6 + x_1 + d_k, d_j = d_{j-1}*d_{j-1} + d_{j-1}: the tree doubles at each line."""
    chain = 'd0 = "x_1 + 1"\n' + "".join(f'd{j} = "d{j - 1}*d{j - 1} + d{j - 1}"\n' for j in range(1, k + 1))
    assert 'l_1 = "6 + x_1"' in FIG3D
    return FIG3D.replace('l_1 = "6 + x_1"', chain + f'l_1 = "6 + x_1 + d{k}"')


@pytest.mark.parametrize("k", [20, 400])
def test_a_long_chain_is_refused_in_one_line_naming_the_limit(k):
    with pytest.raises(LimitError) as info:
        loads(_chained(k), "chain.toml")
    msg = str(info.value)
    assert msg.startswith("chain.toml: definitions.d") and "\n" not in msg, msg
    assert f"symclosure.limits.MAX_SUBSTITUTED_NODES = {limits.MAX_SUBSTITUTED_NODES:,}" in msg


def test_a_short_chain_is_read():
    m = loads(_chained(2), "chain.toml")
    assert m.name.startswith("Fig. 3d")


def test_the_derivations_are_far_below_the_limit():
    for path in sorted((Path(__file__).resolve().parents[2] / "derivations").glob("*.toml")):
        text = path.read_text()
        if "[object]" in text and "[definitions]" in text:
            assert loads(text, str(path)).name
