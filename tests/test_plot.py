"""Pictures of Figs. 8-13 (issue 7, part 4): files are written and readable."""

import argparse
from pathlib import Path

import pytest

from symclosure import InputError
from symclosure.order2.constraints import system_from_text
from symclosure.order2.systemfile import load_system
from symclosure.cli.plot import add_arguments as add_plot_arguments
from symclosure.plot import plot_command, plot_matrices, plot_system

ROOT = Path(__file__).resolve().parents[1]
SECOND = ROOT / "derivations" / "second_order"


def _is_png(p):
    return p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("name", ["fig2b", "fig3d"])
def test_png_and_pdf_for_g3_with_neighbours(tmp_path, name):
    paths = plot_system(load_system(SECOND / f"{name}.toml"), [tmp_path / "a.png", tmp_path / "a.pdf"])
    assert [p.name for p in paths] == ["a.png", "a.pdf"]
    assert _is_png(paths[0]) and paths[1].read_bytes()[:5] == b"%PDF-"


def test_g2_and_g1(tmp_path):
    s2 = system_from_text(["x", "y"], ["y - x**2", "2*x**2 - y"], [0, 0])
    assert _is_png(plot_system(s2, tmp_path / "g2.png")[0])
    s1 = system_from_text(["x"], ["x", "-x"], [0])
    assert _is_png(plot_system(s1, tmp_path / "g1.png", neighbours=False)[0])


def test_refusals(tmp_path):
    with pytest.raises(InputError, match="g <= 3"):
        plot_matrices([("t", [[1, 0, 0, 0]], [], [], [])], ["c"], ["a", "b", "c", "d"], tmp_path / "x.png")
    with pytest.raises(InputError, match=".png or .pdf"):
        plot_matrices([("t", [[1]], [], [], [])], ["c"], ["a"], tmp_path / "x.jpg")


def _run(argv):
    p = argparse.ArgumentParser()
    add_plot_arguments(p)
    return plot_command(p.parse_args(argv))


def test_plot_command_system_and_model_files(tmp_path, capsys):
    out = tmp_path / "fig13.png"
    assert _run([str(SECOND / "fig3d.toml"), "-o", str(out)]) == 0
    assert _is_png(out) and f"wrote {out}" in capsys.readouterr().out
    out = tmp_path / "off.png"
    assert _run([str(SECOND / "fig3d.toml"), "--at", "u_x=1/2,x_1=-1/2,x_2=3/2", "-o", str(out)]) == 0
    out = tmp_path / "fig8.png"  # a hand model file (Fig. 3c, eq. 41): M at its configuration
    assert _run([str(ROOT / "derivations" / "fig3c.toml"), "-o", str(out)]) == 0
    assert _is_png(out)


@pytest.mark.parametrize("output, message", [
    ("/nonexistent/dir/x.png", "the directory /nonexistent/dir does not exist"),
    ("x.jpg", "expected a .png or .pdf output file"),
    ("dir.png", "is a directory"),
])
def test_bad_outputs_are_input_errors_naming_the_path(tmp_path, output, message):
    (tmp_path / "dir.png").mkdir()
    out = output if output.startswith("/") else str(tmp_path / output)
    with pytest.raises(InputError, match=message) as exc:
        _run([str(SECOND / "fig2b.toml"), "-o", str(tmp_path / "fine.png"), "-o", out])
    assert out in str(exc.value)
    assert not (tmp_path / "fine.png").exists()  # refused before anything is drawn or written


def test_an_unwritable_place_is_an_input_error(tmp_path, monkeypatch):
    import symclosure.files

    def refuse(*args, **kw):
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(symclosure.files.tempfile, "mkstemp", refuse)  # the picture is written through files
    out = tmp_path / "x.png"
    with pytest.raises(InputError, match="cannot write \\(Permission denied\\)") as exc:
        plot_matrices([("t", [[1]], [], [], [])], ["c"], ["a"], out)
    assert str(out) in str(exc.value)


def test_plot_through_the_cli_is_a_one_line_error(tmp_path, capsys):
    from symclosure.cli import main

    assert main(["plot", str(SECOND / "fig2b.toml"), "-o", "/nonexistent/dir/x.png"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "/nonexistent/dir/x.png" in err and "Traceback" not in err


def test_a_non_utf8_system_file_is_an_input_error(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_bytes(b"\xff\xfe\x00binary")
    with pytest.raises(InputError, match="not a UTF-8 text file") as exc:
        _run([str(bad), "-o", str(tmp_path / "x.png")])
    assert str(bad) in str(exc.value)


def test_a_geometric_hand_model_is_drawn_from_its_constraint_functions(tmp_path, capsys):
    """Contacts from geometry give the model's own phi(w), so `plot MODEL` draws w0 and its neighbours (issue 12)."""
    from symclosure.cli import main

    out = tmp_path / "fig3d.png"
    assert main(["plot", str(ROOT / "derivations" / "fig3d.toml"), "-o", str(out)]) == 0
    assert out.read_bytes().startswith(b"\x89PNG") and f"wrote {out}" in capsys.readouterr().out


# -- issue 14, items 6 and 7: the exact verdict is the headline; readable pictures -------------
@pytest.fixture
def figures(monkeypatch):
    """The matplotlib figures drawn (kept open instead of closed after writing)."""
    import symclosure.plot as plot

    kept = []
    monkeypatch.setattr(plot.plt, "close", lambda fig: kept.append(fig))
    yield kept
    import matplotlib.pyplot as plt

    for fig in kept:
        plt.figure(fig.number)
        plt.clf()
    plt.close("all")


def _texts(fig):
    out = [fig._suptitle.get_text()] if fig._suptitle is not None else []
    out += [t.get_text() for t in fig.texts]
    for ax in fig.axes:
        out += [ax.get_title(), ax.get_xlabel(), ax.get_ylabel()] + [t.get_text() for t in ax.texts]
        if hasattr(ax, "get_zlabel"):
            out.append(ax.get_zlabel())
    for legend in fig.legends:
        out += [t.get_text() for t in legend.get_texts()]
    return out


ROUNDER = (["x", "y"], ["y + x**2", "-y - 2*x**2"], [0, 0])  # form-closed at order 2; the heuristic says not


def test_the_exact_verdict_is_the_headline_and_a_disagreement_is_explained(tmp_path, figures):
    plot_system(system_from_text(*ROUNDER, name="rounder below"), tmp_path / "r.png")
    (fig,) = figures
    assert fig._suptitle.get_text() == "rounder below\nexact verdict: form-closed (order 2)"
    titles = [ax.get_title() for ax in fig.axes]
    assert titles[0] == "w0: (x, y) = (0, 0),\nthe coordinates\norder 1: undetermined"
    assert titles[1].startswith("§V heuristic, w0 + 1/5 v:\ndoes not tend to return")
    assert "(infeasible there: phi_2 < 0)" in titles[1]
    footer = " ".join(t.get_text() for t in fig.texts)
    assert "the paper's §V heuristic at step 1/5, not a proof" in footer
    assert "It disagrees: the §V heuristic says not-form-closed, the exact test form-closed (order 2)" in footer
    assert "infeasible at second order" in footer


def test_agreeing_heuristic_is_not_called_a_disagreement(tmp_path, figures):
    plot_system(load_system(SECOND / "fig3d.toml"), tmp_path / "a.png")
    texts = _texts(figures[0])
    assert texts[0].endswith("exact verdict: form-closed (order 2)")
    assert not any("disagrees" in t for t in texts)


def test_g3_axes_are_motions_with_few_ticks_and_a_section_along_the_free_line(tmp_path, figures):
    plot_system(load_system(SECOND / "fig3d.toml"), tmp_path / "a.png")
    fig = figures[0]
    ax3 = fig.axes[0]
    assert (ax3.get_xlabel(), ax3.get_ylabel(), ax3.get_zlabel()) == ("$\\dot{u}_{x}$", "$\\dot{x}_{1}$", "$\\dot{x}_{2}$")
    assert list(ax3.get_xticks()) == [-1, 0, 1] and list(ax3.get_zticks()) == [-1, 0, 1]
    section = fig.axes[1]  # the 2-D view on the plane orthogonal to the free line u_x = x_1 = x_2
    assert section.get_title() == "w0, seen along the free line:\nonly 0 is permitted"
    assert (section.get_xlabel(), section.get_ylabel()) == ("along (-1, 1, 0)", "along (-1, -1, 2)")
    legend = [t.get_text() for t in fig.legends[0].get_texts()]
    assert "free line (exact)" in legend and "back towards w0" in legend
    sizes = [t.get_fontsize() for ax in fig.axes for t in ax.texts] + [ax.title.get_fontsize() for ax in fig.axes]
    assert min(sizes) >= 9  # no font below 9 pt: readable at 100 dpi


def test_section_basis_is_orthogonal_to_the_line_and_uses_motion_names_on_axes():
    from symclosure.plot import _direction_label, section_basis

    for v in [(1, 1, 1), (0, 0, 1), (3, -2, 5)]:
        a, b = section_basis(v)
        assert sum(x * y for x, y in zip(a, v)) == 0 and sum(x * y for x, y in zip(b, v)) == 0
        assert sum(x * y for x, y in zip(a, b)) == 0
    assert _direction_label((0, 1, 0), ["u_x", "u_y", "psi_z"]) == "$\\dot{u}_{y}$"
    assert _direction_label((1, -1, 0), ["u_x", "u_y", "psi_z"]) == "along (1, -1, 0)"


def test_long_row_names_are_numbered_with_a_key(tmp_path, figures):
    _run([str(ROOT / "derivations" / "fig3c.toml"), "-o", str(tmp_path / "c.png")])
    fig = figures[0]
    labels = [t.get_text() for ax in fig.axes for t in ax.texts]
    assert {"1", "2", "3", "4"} <= set(labels)
    key = " ".join(t.get_text() for t in fig.texts)
    assert "Rows: 1 = contact left (jaw1, phalanx 1);" in key and "4 =" in key
    assert fig._suptitle.get_text().endswith("exact verdict: form-closed (order 1)")


def test_a_model_picture_draws_the_hand_and_the_object(tmp_path, figures, capsys):
    from matplotlib.patches import Polygon as PolygonPatch

    from symclosure.cli import main

    assert main(["plot", str(ROOT / "derivations" / "fig3d.toml"), "-o", str(tmp_path / "d.png")]) == 0
    fig = figures[0]
    scene = fig.axes[0]
    assert scene.get_title().startswith("the grasp at w0")
    boxes = [p for p in scene.patches if isinstance(p, PolygonPatch)]
    assert len(boxes) == 1  # the box of size 2 x 2 about (0, 0)
    xs = sorted({round(float(x), 9) for x, _ in boxes[0].get_xy()})
    assert xs == [-1.0, 1.0]
    assert {"left", "right"} <= {t.get_text() for t in scene.texts}
    assert fig._suptitle.get_text().endswith("exact verdict: form-closed (order 2)")


def test_rounded_pads_are_drawn_as_circles(tmp_path, figures):
    from matplotlib.patches import Circle

    from symclosure.model.modelfile import loads
    from symclosure.plot import grasp_scene

    text = (ROOT / "derivations" / "fig3d.toml").read_text(encoding="utf-8")
    text = text.replace('kind = "point", point = [0, 0]', 'kind = "rounded", center = [0, 0], radius = 1')
    text = text.replace("x_1 = -1\n", "x_1 = -2\n").replace("x_2 = 1\n", "x_2 = 2\n")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    grasp_scene(loads(text, "rounded.toml"))(ax)
    circles = [p for p in ax.patches if isinstance(p, Circle)]
    assert sorted(round(float(c.center[0]), 9) for c in circles) == [-2.0, 2.0]
    assert all(c.radius == 1 for c in circles)
    plt.close(fig)


def test_a_model_with_more_than_three_motions_is_drawn_as_the_grasp_with_its_exact_verdict(tmp_path, figures):
    """g = 7 (Fig. 4): no cone can be drawn, but the hand, the disc and the verdict can."""
    out = tmp_path / "fig4.png"
    _run([str(ROOT / "derivations" / "fig4.toml"), "-o", str(out)])
    assert _is_png(out)
    (fig,) = figures
    assert len(fig.axes) == 1 and fig.axes[0].get_title().startswith("the grasp at w0")
    assert fig._suptitle.get_text().endswith("exact verdict: not-form-closed (order 1)")
    assert "g = 7 grasp motion components: the cone of M is drawn for g <= 3 only." in " ".join(t.get_text() for t in fig.texts)
    assert {"f1 distal", "f2 proximal", "palm"} <= {t.get_text() for t in fig.axes[0].texts}
    with pytest.raises(InputError, match="g <= 3"):  # a matrix alone, without a grasp to draw, is still refused
        plot_matrices([], ["c"], ["a", "b", "c", "d"], tmp_path / "x.png")


# -- readability review: legends say what the colours and marks are; labels never stack ----------------
def _legend(fig):
    return [t.get_text() for legend in fig.legends for t in legend.get_texts()]


def test_each_shaded_half_plane_has_its_own_legend_patch(tmp_path, figures):
    from symclosure.plot import PERMITTED_LABEL

    plot_system(system_from_text(*ROUNDER, names=["above", "below"], name="r"), tmp_path / "r.png")
    legend = _legend(figures[0])
    assert "above: its forbidden side (shaded)" in legend and "below: its forbidden side (shaded)" in legend
    assert PERMITTED_LABEL in legend and "permitted: not shaded" not in legend
    fig = figures[0]
    top = max(ax.get_position().y1 for ax in fig.axes)
    assert 1 - top < 1.8 / fig.get_size_inches()[1]  # no empty band under the headline


def test_sampled_directions_are_few_marked_and_explained(tmp_path, figures):
    from symclosure.plot import _SAMPLES, SAMPLE_LABEL

    plot_system(load_system(SECOND / "fig2b.toml"), tmp_path / "t.png")
    fig = figures[0]
    assert SAMPLE_LABEL in _legend(fig)
    marks = [c for ax in fig.axes for c in ax.collections if c.get_label() == SAMPLE_LABEL]
    assert marks and all(0 < len(c._offsets3d[0]) <= _SAMPLES for c in marks)


def test_constraint_labels_are_spread_apart_and_beside_arrow_tips(tmp_path, figures):
    from symclosure.plot import _spread_labels

    a, b = _spread_labels([(0.5, 0, 0), (0.52, 0.3, 0.01)], ["contact left", "unidirectional actuator"])
    assert abs(a[2] - b[2]) >= 0.12  # two arrows seen nearly on top of each other: labels one above the other
    far = _spread_labels([(1, 0, 0), (-1, 0, 0)], ["a", "b"])
    assert [list(p) for p in far] == [[1, 0, 0], [-1, 0, 0]]  # nothing to move
    plot_system(load_system(SECOND / "fig3d.toml"), tmp_path / "a.png")
    section = figures[0].axes[1]
    left = next(t for t in section.texts if t.get_text() == "left")
    assert left.get_ha() == "right" and left.xy[0] < 0  # its arrow points to -x: the text ends at the tip


def test_the_grasp_panel_has_units_its_marks_in_the_legend_and_titles_say_what_w0_is(tmp_path, figures, capsys):
    from symclosure.cli import main

    assert main(["plot", str(ROOT / "derivations" / "fig3d.toml"), "-o", str(tmp_path / "d.png")]) == 0
    fig = figures[0]
    scene = fig.axes[0]
    assert scene.get_xlabel() == "x (palm frame, model length units)" and scene.get_ylabel() == "y (model length units)"
    legend = _legend(fig)
    assert "point pad (fingertip)" in legend and "contact (arrow: its normal, into the object)" in legend
    assert fig.axes[1].get_title().startswith("w0: (u_x, x_1, x_2) = (0, 0, 0),\ndisplacements from the configuration")
    assert len(fig.axes) == 5  # five panels; the legend fills the sixth cell: no empty axes
    assert main(["plot", str(SECOND / "fig3d.toml"), "-o", str(tmp_path / "s.png")]) == 0
    assert figures[1].axes[0].get_title().startswith("w0: (u_x, x_1, x_2) = (0, -1, 1),\nthe coordinates")
