"""The plot contract and figures an engineer can trust.

Every check reads the drawn data, labels and limits back from the matplotlib objects and
compares them with the result's own data (or the case), never with the plotting code's
own arithmetic. Figures are made without pyplot (``Figure()``) unless pyplot is what is
tested, and pyplot figures are closed.
"""

from __future__ import annotations

import io
import re
import tomllib

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.axes import Axes
from matplotlib.figure import Figure

import cablebody as cb
from cablebody.commands.figures import save_figures
from cablebody.plotting import frequency as frequency_plots
from cablebody.plotting import statics as statics_plots
from cablebody.plotting._axes import CONSTANT_MARGIN

from conftest import DATA, EXAMPLES


def load(name):
    return cb.load_case(EXAMPLES / f"{name}.toml")


@pytest.fixture(autouse=True)
def no_figures_left():
    """Each test leaves no pyplot figure behind."""
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def ha():
    return cb.statics(load("hopland_HA_0.566"))


@pytest.fixture(scope="module")
def seabed():
    return cb.statics(load("mooring_two_point_seabed"))


@pytest.fixture(scope="module")
def nylon():
    return cb.frequency(load("breslin_nylon_vertical"))


@pytest.fixture(scope="module")
def buoy():
    return cb.frequency(load("buoy_catenary_mooring"))


@pytest.fixture(scope="module")
def run():
    return cb.transient(load("hopland_HA_accelerating_linear"), elements=6, end_time=300)


@pytest.fixture(scope="module")
def kite():
    case = load("delaurier_kite")
    result = cb.stability(case)
    lengths = np.geomspace(0.3, 1.2, 5)  # m, either side of the 0.57 m critical length
    locus = cb.root_locus(case, "cable.length", lengths, region=result.lateral.region)
    return result, locus


def drawn(figure: Figure) -> Figure:
    """Lay the figure out and draw it (tick labels and offsets exist only after a draw)."""
    figure.savefig(io.BytesIO(), format="png", dpi=40)
    return figure


def axes_list(value) -> list[Axes]:
    return list(np.asarray(value, dtype=object).ravel()) if not isinstance(value, Axes) else [value]


def labelled_lines(ax) -> list:
    return [line for line in ax.get_lines() if not line.get_label().startswith("_")]


# ----------------------------------------------------------------------------- contract
PLOTS = [
    ("ha", "shape", 1),
    ("ha", "plan", 1),
    ("ha", "3d", 1),
    ("ha", "tension", 2),
    ("ha", "overview", 3),
    ("buoy", "force_operators", 2),
    ("buoy", "spring_rates", 2),
    ("buoy", "raos", 2),
    ("run", "overview", 3),
    ("run", "top_tension", 1),
    ("run", "angles", 1),
    ("run", "snapshots", 1),
]


@pytest.mark.parametrize(("fixture", "kind", "panels"), PLOTS)
def test_plot_returns_axes_on_a_pyplot_figure_and_writes_nothing(
    request, tmp_path, monkeypatch, fixture, kind, panels
):
    """``ax=None``: a new pyplot figure (it displays in Jupyter, ``plt.show()`` shows it);
    the Axes (one panel) or an array of Axes (several) come back; no file appears."""
    monkeypatch.chdir(tmp_path)
    result = request.getfixturevalue(fixture)
    value = result.plot(kind=kind)
    axes = axes_list(value)
    assert (isinstance(value, Axes)) == (panels == 1)
    assert len(axes) == panels and all(isinstance(ax, Axes) for ax in axes)
    assert plt.fignum_exists(axes[0].figure.number)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(("fixture", "kind", "panels"), PLOTS)
def test_plot_on_a_given_figure_uses_no_pyplot(request, fixture, kind, panels):
    """A Figure made without pyplot (what the command line passes) gets the panels, and
    pyplot gains no figure (compared with what it held before: other tests in the same
    process may have left theirs open)."""
    result = request.getfixturevalue(fixture)
    before = set(plt.get_fignums())
    figure = Figure()
    axes = axes_list(result.plot(ax=figure, kind=kind))
    assert all(ax.figure is figure for ax in axes) and len(axes) == panels
    assert set(plt.get_fignums()) == before


def test_stability_locus_and_critical_plots_follow_the_contract(kite):
    result, locus = kite
    point = cb.critical_length(load("delaurier_kite"), family="lateral", points=6)
    assert isinstance(result.plot(ax=Figure()), Axes)
    assert len(result.plot(ax=Figure(), kind="root_extraction")) == 2
    assert isinstance(locus.plot(ax=Figure()), Axes)
    assert len(locus.plot(ax=Figure(), kind="real_part", critical=point)) == 2
    ax = point.plot()
    assert plt.fignum_exists(ax.figure.number)
    (margins, *_) = labelled_lines(ax)
    np.testing.assert_array_equal(margins.get_ydata(), point.margins)
    np.testing.assert_array_equal(margins.get_xdata(), point.values)


@pytest.mark.parametrize("fixture", ["ha", "buoy", "run"])
def test_unknown_kind_is_refused(request, fixture):
    with pytest.raises(ValueError, match="kind must be one of"):
        request.getfixturevalue(fixture).plot(ax=Figure(), kind="nope")


def test_a_colour_bar_goes_on_the_figure_of_the_given_axes(kite):
    """plot_locus puts its colour bar on ``ax.figure``, not pyplot's."""
    _, locus = kite
    figure = Figure()
    ax = locus.plot(ax=figure.add_subplot())
    assert len(figure.axes) == 2 and plt.get_fignums() == []
    assert figure.axes[1].get_ylabel() == "cable.length (m)"
    assert ax.get_xlabel() == r"$\lambda_r$ (1/s)"


# ----------------------------------------------------------------------------- round-off
def test_operators_zero_by_symmetry_are_not_drawn(nylon):
    """The vertical line's cross terms are round-off (below 1e-9 of the largest operator,
    the stated threshold): not drawn, and named in a note; the others drawn exactly."""
    operators = nylon.velocity_operators
    largest = np.abs(operators).max()
    assert np.abs(operators[:, 0, 1]).max() < 1e-9 * largest  # the data: round-off
    assert np.abs(operators[:, 1, 0]).max() < 1e-9 * largest
    amplitude, phase = nylon.plot(ax=Figure(), kind="force_operators")
    lines = {line.get_label(): line for line in labelled_lines(amplitude)}
    assert set(lines) == {"dX/dxdot", "dZ/dzdot"}
    np.testing.assert_array_equal(lines["dX/dxdot"].get_ydata(), np.abs(operators[:, 0, 0]))
    assert {line.get_label() for line in labelled_lines(phase)} == set(lines)
    assert any("zero by symmetry" in text.get_text() for text in amplitude.texts)
    assert phase.get_legend() is not None and amplitude.get_legend() is not None


def test_equal_cross_operators_are_both_visible(buoy):
    """Reciprocity makes dX/dzdot = dZ/dxdot for the catenary: the second is dashed and
    labelled as equal, so neither hides the other unannounced."""
    operators = buoy.velocity_operators
    np.testing.assert_allclose(operators[:, 1, 0], operators[:, 0, 1], rtol=1e-6)
    amplitude, _ = buoy.plot(ax=Figure(), kind="force_operators")
    lines = {line.get_label(): line for line in labelled_lines(amplitude)}
    assert len(lines) == 4
    second = lines["dZ/dxdot (= dX/dzdot)"]
    assert second.get_linestyle() == "--" and lines["dX/dzdot"].get_linestyle() == "-"


def test_a_constant_angle_has_no_offset_and_sensible_limits(ha):
    """The towed cable's angle is constant to 1e-14 rad: the axis reads plain numbers
    (no ``1e-10+6.53e1``) and spans -+5 % around the value."""
    angle = np.degrees(ha.angle)
    assert np.ptp(angle) < 1e-9 * angle.max()  # the data: constant
    figure = Figure()
    _, angle_ax = ha.plot(ax=figure, kind="tension")
    drawn(figure)
    assert angle_ax.yaxis.get_offset_text().get_text() == ""
    low, high = angle_ax.get_ylim()
    np.testing.assert_allclose([low, high], angle.mean() * np.array([0.95, 1.05]), rtol=1e-12)
    assert CONSTANT_MARGIN == 0.05


def test_a_constant_tension_has_a_plain_colour_bar():
    """Breslin's weightless line has one tension: one colour, a -+5 % colour scale around
    it, and no ``+8.8964e3`` offset on the colour bar."""
    result = cb.statics(load("breslin_nylon_vertical"))
    assert np.ptp(result.tension) == 0.0
    figure = Figure()
    ax = result.plot(ax=figure)
    drawn(figure)
    (lines,) = ax.collections[:1]
    tension = result.tension[0]
    np.testing.assert_allclose([lines.norm.vmin, lines.norm.vmax], [0.95 * tension, 1.05 * tension])
    colour_bar = figure.axes[1]
    assert colour_bar.yaxis.get_offset_text().get_text() == ""
    labels = [label.get_text() for label in colour_bar.get_yticklabels() if label.get_text()]
    assert labels and all(re.fullmatch(r"[\d,.−-]+", text) for text in labels), labels


# ----------------------------------------------------------------------------- labels
def figures_of_every_kind(ha, seabed, buoy, nylon, run, kite):
    result, locus = kite
    figures = []
    plots = [
        (ha, "overview"), (seabed, "overview"), (buoy, "force_operators"),
        (buoy, "spring_rates"), (buoy, "raos"), (nylon, "force_operators"),
        (nylon, "spring_rates"), (run, "overview"), (result, "roots"),
        (result, "root_extraction"), (locus, "locus"), (locus, "real_part"),
    ]  # fmt: skip
    for obj, kind in plots:
        figure = Figure(layout="constrained")
        obj.plot(ax=figure, kind=kind, title="the_case")
        figures.append((f"{type(obj).__name__}:{kind}", figure))
    return figures


@pytest.fixture(scope="module")
def every_figure(ha, seabed, buoy, nylon, run, kite):
    return figures_of_every_kind(ha, seabed, buoy, nylon, run, kite)


UNIT = re.compile(r"\(.+\)")


def test_every_axis_names_a_quantity_and_its_unit(every_figure):
    """Each y label, and each x label that is shown, ends with a unit in parentheses
    (``(-)`` for a ratio); every figure has x labels."""
    for name, figure in every_figure:
        assert any(ax.get_xlabel() for ax in figure.axes), name
        for ax in figure.axes:
            label = ax.get_ylabel()
            assert label and UNIT.search(label), (name, label)
            assert not ax.get_xlabel() or UNIT.search(ax.get_xlabel()), (name, ax.get_xlabel())


def test_every_multi_curve_plot_has_a_legend(every_figure):
    for name, figure in every_figure:
        for ax in figure.axes:
            if len(labelled_lines(ax)) >= 2:
                assert ax.get_legend() is not None, (name, ax.get_title())


def test_the_case_name_is_in_every_title(every_figure):
    """``title=`` (the CLI passes the file's stem, never its path) starts the titles."""
    for name, figure in every_figure:
        titles = [ax.get_title() for ax in figure.axes]
        titles.append(figure.get_suptitle())
        assert any("the_case" in title for title in titles), (name, titles)


def test_the_critical_length_branches_are_in_si_with_a_legend(kite):
    """SI by default (m, as the rest of the report); the branches in the legend."""
    _, locus = kite
    top, bottom = locus.plot(ax=Figure(), kind="real_part")
    assert bottom.get_xlabel() == "cable.length (m)"
    lines = labelled_lines(top)
    assert lines[0].get_label() == "branch 1 (least damped)"
    np.testing.assert_array_equal(lines[0].get_xdata(), locus.values)  # m, not ft


# ----------------------------------------------------------------------------- geometry
def test_snapshots_trail_to_minus_x_as_the_statics_does(run):
    """x from the towing point: the cable trails to -x, as in every statics figure (the
    statics of the same case puts the free end at negative x, the towing point at 0)."""
    statics = cb.statics(load("hopland_HA_accelerating_linear"))
    assert statics.x[0] < statics.x[-1] == 0.0
    ax = run.plot(ax=Figure(), kind="snapshots", times=[0.0, 300.0])
    snapshots = [line for line in labelled_lines(ax) if line.get_label().startswith("t =")]
    assert len(snapshots) == 2
    for line, index in zip(snapshots, (0, -1), strict=True):
        np.testing.assert_array_equal(line.get_xdata(), run.x[index] - run.x[index, -1])
        np.testing.assert_array_equal(line.get_ydata(), run.z[index])
        assert line.get_xdata()[0] < 0.0
    # The first snapshot is the statics seed: its free end where the statics puts it (the
    # linked elements are straight chords of the curve: 1 %).
    assert snapshots[0].get_xdata()[0] == pytest.approx(statics.x[0] - statics.x[-1], rel=1e-2)
    (surface,) = [line for line in ax.get_lines() if line.get_label() == "free surface"]
    assert set(surface.get_ydata()) == {run.case.fluid.free_surface}


def test_shape_draws_the_seabed_and_the_free_surface(seabed):
    ax = seabed.plot(ax=Figure())
    levels = {line.get_label(): set(line.get_ydata()) for line in ax.get_lines()}
    assert levels["seabed"] == {seabed.case.ends.anchor[1]}
    assert levels["free surface"] == {seabed.case.fluid.free_surface}


def test_no_free_surface_in_air():
    ax = cb.statics(load("kite_tethered")).plot(ax=Figure())
    assert "free surface" not in [line.get_label() for line in ax.get_lines()]


def test_negative_wall_tension_is_explained(seabed):
    """On the seabed the effective tension is ~0, so the wall tension is negative: the
    curve is labelled with its formula and an annotation says why."""
    assert seabed.wall_tension.min() < 0.0
    tension_ax, _ = seabed.plot(ax=Figure(), kind="tension")
    _, wall = labelled_lines(tension_ax)
    np.testing.assert_array_equal(wall.get_ydata(), seabed.wall_tension)
    assert r"\rho g A (z_s - z)" in wall.get_label()
    (note,) = tension_ax.texts
    assert "not a slack cable" in note.get_text()
    np.testing.assert_allclose(note.xy, (seabed.arc_length[np.argmin(seabed.wall_tension)],
                                         seabed.wall_tension.min()))  # fmt: skip


def test_no_wall_tension_note_when_it_stays_positive():
    result = cb.statics(load("kite_tethered"))
    assert result.wall_tension.min() > 0.0
    tension_ax, _ = result.plot(ax=Figure(), kind="tension")
    assert len(tension_ax.texts) == 0


# ----------------------------------------------------------------------------- frequency
def test_spring_rates_of_a_taut_vertical_line_have_breslin_closed_form(nylon):
    assert frequency_plots.is_taut_vertical(nylon)
    surge, heave = nylon.plot(ax=Figure(), kind="spring_rates")
    for ax, name in ((surge, "omega l / c (-)"), (heave, "omega l / kappa (-)")):
        assert ax.get_xlabel() == name
        assert any("x cot x" in line.get_label() for line in labelled_lines(ax))


def test_spring_rates_of_a_catenary_have_no_closed_form_and_no_spike(buoy):
    """A catenary: no taut-string comparison, against omega; Breslin's y range; the curve
    broken at poles (no joined jump of more than the y range), nothing beyond -+20."""
    assert not frequency_plots.is_taut_vertical(buoy)
    static = -buoy.cable.static_impedance
    surge, heave = buoy.plot(ax=Figure(), kind="spring_rates")
    for ax, (row, column) in ((surge, (0, 0)), (heave, (1, 1))):
        (curve,) = labelled_lines(ax)
        assert ax.get_xlabel() == "omega (rad/s)"
        assert ax.get_ylim() == frequency_plots.SPRING_RATE_LIMITS
        assert ax.get_xlim() == (buoy.omega.min(), buoy.omega.max())
        y = curve.get_ydata()
        finite = y[np.isfinite(y)]
        assert np.all(np.abs(finite) <= 20)
        pairs = np.column_stack([y[:-1], y[1:]])
        pairs = pairs[np.all(np.isfinite(pairs), axis=1)]
        assert np.all(np.abs(np.diff(pairs, axis=1)) <= 7.0)
        # The drawn points are the data (-Re K / K(0)) where they are drawn.
        expected = -buoy.impedance[:, row, column].real / static[row, column]
        x = curve.get_xdata()
        drawn_points = np.isfinite(y)
        np.testing.assert_allclose(y[drawn_points], np.interp(x[drawn_points], buoy.omega,
                                                              expected), rtol=1e-12)  # fmt: skip


def test_rao_axis_stops_at_the_data_and_names_the_frequency_beyond(buoy):
    amplitude, phase = buoy.plot(ax=Figure(), kind="raos")
    assert amplitude.get_xlim() == phase.get_xlim() == (buoy.omega.min(), buoy.omega.max())
    natural = buoy.natural_frequencies
    beyond = natural[natural > buoy.omega.max()]
    assert beyond.size == 1
    dotted = [line for line in amplitude.get_lines() if line.get_linestyle() == ":"]
    assert sorted(line.get_xdata()[0] for line in dotted) == pytest.approx(
        sorted(natural[natural <= buoy.omega.max()])
    )
    assert any(f"{beyond[0]:.3g}" in text.get_text() for text in amplitude.texts)
    assert phase.get_legend() is not None


# ----------------------------------------------------------------------------- files
def test_save_figures_prefixes_the_case_name(ha, tmp_path):
    """Two cases in one folder do not overwrite each other."""
    first = save_figures({"statics": ha.plot(ax=Figure(), kind="overview")}, tmp_path, "one")
    second = save_figures({"statics": ha.plot(ax=Figure(), kind="overview")}, tmp_path, "two")
    assert [p.name for p in first + second] == ["one_statics.png", "two_statics.png"]
    assert all(p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for p in first + second)


def test_statics_figure_title_is_the_name_not_a_path(ha):
    figure = Figure()
    statics_plots.plot_statics(ha, ax=figure, title="hopland_HA_0.566")
    assert figure.get_suptitle() == "hopland_HA_0.566"


# ----------------------------------------------------------------------------- reference
def test_the_demo_reads_the_reference_file_the_tests_read():
    """One copy of the published numbers: package data, read by the demo and by the tests
    (``conftest.DATA``)."""
    from cablebody.commands.reference import delaurier_critical_lengths, reference

    for name in ("vaz_patel_1995", "breslin_1974", "delaurier_kite"):
        assert reference(name) == tomllib.loads((DATA / f"{name}.toml").read_text())
    speed, pairs = delaurier_critical_lengths()
    assert speed == pytest.approx(25 * 0.3048)
    assert pairs[1] == pytest.approx((1.09 * 0.3048, 1.82 * 0.3048))  # R_a, L_cr in m
