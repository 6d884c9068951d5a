"""The statics outputs of lines in 3D (issue 10, item 5): Dataset, NetCDF file, plots, the
command line's summary and JSON, the notebook table.

The line is the two-point mooring example (``mooring_two_point_seabed``, a closed-form
catenary with part of the line on the seabed) cut into three sections of the same cable,
with a clump weight and a float that are neutrally buoyant (mass = density x volume) and
have no drag: the same physical line as the uniform example, so its planar equilibrium is
the uniform one's, now with two section joints and two attachments. Turned about the z
axis through the fairlead by a heading, it is a line in 3D whose exact equilibrium is the
planar one turned (the problem is invariant under rotations about the vertical in still
water). :class:`TurnedStatics`, the test double of the 3D result contract
(docs/architecture.md, "The statics result in three dimensions"), builds that answer from
the planar solve; the outputs are checked against its numbers and against the planar
result they came from, never against the output code's own arithmetic.
"""

from __future__ import annotations

import json
import math
import tomllib
from dataclasses import dataclass
from functools import cached_property

import matplotlib.pyplot as plt
import numpy as np
import pytest
import xarray as xr
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from mpl_toolkits.mplot3d.art3d import Line3DCollection
from typer.testing import CliRunner

import cablebody as cb
from cablebody.case import case_from_dict
from cablebody.cli import app
from cablebody.commands.statics import format_summary
from cablebody.io import VARIABLES, read_netcdf, write_netcdf
from cablebody.io.statics import statics_summary
from cablebody.plotting import statics as plots
from cablebody.statics.result import Joint, StaticsResult

from conftest import EXAMPLES

HEADING = math.radians(30.0)  # the turn about z, from +x towards +y
DENSITY = 1025.0  # kg/m^3, the example's
SECTION_LENGTHS = (80.0, 90.0, 80.0)  # m, bottom to top: the example's 250 m line
CLUMP_AT, FLOAT_AT = 40.0, 200.0  # m from the anchor: on the seabed, and suspended
#: Round-off of turning coordinates of a few hundred metres (a few ulps of 200 m).
ROUND_OFF = 1e-12  # m


def turn(points, heading: float = HEADING) -> np.ndarray:
    """Points ``(..., 3)`` turned by ``heading`` about the z axis through the origin."""
    points = np.asarray(points, float)
    c, s = math.cos(heading), math.sin(heading)
    x, y = points[..., 0], points[..., 1]
    return np.stack([c * x - s * y, s * x + c * y, points[..., 2]], axis=-1)


def composite_data(heading: float = HEADING) -> dict:
    """The example as three equal sections with a neutral clump weight and float, its
    anchor turned by ``heading`` about the fairlead (at the origin in x and y)."""
    data = tomllib.loads((EXAMPLES / "mooring_two_point_seabed.toml").read_text())
    cable = data.pop("cable")
    section = {key: cable[key] for key in ("diameter", "mass_per_length", "axial_stiffness")}
    anchor = turn([-200.0, 0.0, -80.0], heading)
    data["ends"] = {"anchor": [float(v) for v in anchor], "fairlead": [0.0, 0.0, -2.0]}
    data["cable"] = {
        "sections": [{**section, "length": length} for length in SECTION_LENGTHS],
        "attachments": [
            {"kind": "mass", "at": CLUMP_AT, "mass": 500.0, "volume": 500.0 / DENSITY,
             "name": "clump"},
            {"kind": "float", "at": FLOAT_AT, "volume": 0.4, "mass": 0.4 * DENSITY},
        ],
    }  # fmt: skip
    return data


def composite_case(heading: float = HEADING):
    return case_from_dict(composite_data(heading))


def _toml_value(value) -> str:
    if isinstance(value, list):
        return "[" + ", ".join(_toml_value(item) for item in value) + "]"
    return json.dumps(value)  # a JSON string or number is a TOML one


def to_toml(data: dict) -> str:
    """A case file for ``data``: tables of values, and lists of tables inside them (the
    cable's sections and attachments)."""
    lines = []
    for name, table in data.items():
        lists = {k: v for k, v in table.items() if isinstance(v, list) and isinstance(v[0], dict)}
        lines.append(f"[{name}]")
        lines += [f"{k} = {_toml_value(v)}" for k, v in table.items() if k not in lists]
        for key, entries in lists.items():
            for entry in entries:
                lines.append(f"[[{name}.{key}]]")
                lines += [f"{k} = {_toml_value(v)}" for k, v in entry.items()]
    return "\n".join(lines) + "\n"


@dataclass(frozen=True)
class TurnedStatics(StaticsResult):
    """Test double of a 3D statics result: the planar equilibrium of ``planar_case`` (the
    same physical line in the x-z plane) turned by ``heading`` about the z axis.

    The planar ``profile`` and ``ends`` are those of the uniform solve; the 3D contract
    (``x``, ``y``, ``tangent``, ``joints``, ``touchdown``, ``wall_tension``) is that
    profile turned. At a joint the tension is continuous and the neutral attachments carry
    no load, so each point's tension below and above is the profile's.
    """

    heading: float = 0.0

    @cached_property
    def _turned(self) -> np.ndarray:
        x0, z, _, _ = self._sampled
        return turn(np.column_stack([x0, np.zeros_like(x0), z]), self.heading)

    @property
    def x(self):
        return self._turned[:, 0]

    @property
    def y(self):
        return self._turned[:, 1]

    @cached_property
    def tangent(self):
        angle = self._sampled[3]
        planar = np.column_stack([np.cos(angle), np.zeros_like(angle), np.sin(angle)])
        return turn(planar, self.heading)

    @property
    def angle(self):
        return np.arctan2(self.tangent[:, 2], self.tangent[:, 0])

    @property
    def wall_tension(self):
        fluid, diameter = self.case.fluid, self.line.sections[0].diameter
        area = math.pi * diameter**2 / 4.0
        return self.tension + fluid.density * fluid.gravity * area * (self.z - fluid.free_surface)

    def _point(self, s: float) -> tuple[np.ndarray, float]:
        x0, z, tension, _ = self.at(s)[:, 0]
        return turn([x0, 0.0, z], self.heading), float(tension)

    @cached_property
    def joints(self):
        line = self.line
        points = [(section.start, "joint", f"joint {section.index - 1}-{section.index}")
                  for section in line.sections[1:]]  # fmt: skip
        points += [(a.at, a.kind, a.name) for a in line.attachments]
        out = []
        for s, kind, name in sorted(points):
            position, tension = self._point(s)
            out.append(Joint(s, kind, name, position, tension, tension))
        return tuple(out)

    @property
    def touchdown(self):
        return self._point(self.length_on_seabed)[0]


@pytest.fixture(autouse=True)
def no_figures_left():
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def planar():
    """The uniform example in the x-z plane: the closed-form catenary."""
    return cb.statics(cb.load_case(EXAMPLES / "mooring_two_point_seabed.toml"))


def double(planar, heading: float) -> TurnedStatics:
    return TurnedStatics(
        case=composite_case(heading),
        length_on_seabed=planar.length_on_seabed,
        solver=planar.solver,
        iterations=planar.iterations,
        residual=planar.residual,
        profile=planar.profile,
        ends=planar.ends,
        samples=np.vstack([planar.x, planar.z, planar.tension, planar.angle]),
        heading=heading,
    )


@pytest.fixture(scope="module")
def turned(planar):
    return double(planar, HEADING)


@pytest.fixture(scope="module")
def solved():
    """The composite line in 3D solved by ``cb.statics`` (shooting in 3D)."""
    return cb.statics(composite_case())


#: Solver against the closed-form catenary turned: the shooting integrates at
#: ``[statics] rtol`` = 1e-11; a thousand times that covers its accumulation over the
#: line's pieces and the closed form's own tolerance, in tension (relative) and in
#: position (relative to the 200 m span).
SOLVER_RTOL = 1e-8


def test_the_solver_gives_the_doubles_answer(turned, solved):
    """The 3D solve of the composite line is the planar closed form turned: the same
    joints (kinds, names, order), positions and tensions, and the same samples."""
    assert not solved.planar
    assert [(j.s, j.kind, j.name) for j in solved.joints] == [
        (j.s, j.kind, j.name) for j in turned.joints
    ]
    atol = SOLVER_RTOL * 200.0  # m
    for got, expected in zip(solved.joints, turned.joints, strict=True):
        np.testing.assert_allclose(got.position, expected.position, atol=atol)
        scale = solved.top_tension
        assert got.tension_below == pytest.approx(expected.tension_below, abs=SOLVER_RTOL * scale)
        assert got.tension_above == pytest.approx(expected.tension_above, abs=SOLVER_RTOL * scale)
    for name in ("x", "y", "z"):
        np.testing.assert_allclose(getattr(solved, name), getattr(turned, name), atol=atol)
    np.testing.assert_allclose(solved.touchdown, turned.touchdown, atol=atol)
    assert solved.layback_y == pytest.approx(turned.layback_y, abs=atol)


def test_the_double_is_the_planar_line_turned_and_not_planar(planar, turned):
    """The double keeps distances from the fairlead's vertical, heights and tensions, and
    its ends are those of the turned case (independent: the case file's points)."""
    assert not turned.planar
    np.testing.assert_allclose(np.hypot(turned.x, turned.y), np.abs(planar.x), atol=ROUND_OFF)
    np.testing.assert_array_equal(turned.z, planar.z)
    np.testing.assert_allclose(turned.x[0], -200.0 * math.cos(HEADING), atol=ROUND_OFF)
    assert turned.layback_y == pytest.approx(200.0 * math.sin(HEADING), abs=ROUND_OFF)
    np.testing.assert_allclose(np.linalg.norm(turned.tangent, axis=1), 1.0, atol=1e-15)


# ----------------------------------------------------------------------------- Dataset
@pytest.fixture(scope="module", params=["turned", "solved"])
def line(request):
    """The composite line in 3D: the double, and the solver's answer."""
    return request.getfixturevalue(request.param)


@pytest.fixture(scope="module")
def dataset(line):
    return line.to_dataset()


def test_dataset_has_the_line_in_3d_along_s(line, dataset):
    np.testing.assert_array_equal(dataset["y"].values, line.y)
    for index, axis in enumerate("xyz"):
        np.testing.assert_array_equal(dataset[f"tangent_{axis}"].values, line.tangent[:, index])
    assert float(dataset["layback_y"]) == line.layback_y
    np.testing.assert_array_equal(
        [float(dataset[f"touchdown_{axis}"]) for axis in "xyz"], line.touchdown
    )


def test_dataset_section_index_follows_the_case_file_lengths(dataset):
    """Section 0 up to 80 m, 1 from 80 m to 170 m, 2 above (the upper one at a joint, as
    ``profile`` gives the value just above it)."""
    s = dataset["s"].values
    expected = np.searchsorted(np.cumsum(SECTION_LENGTHS)[:-1], s, side="right")
    np.testing.assert_array_equal(dataset["section"].values, expected)
    assert set(dataset["section"].values) == {0, 1, 2}


def test_dataset_joints_bottom_to_top(line, dataset):
    assert dataset.sizes["joint"] == 4
    np.testing.assert_array_equal(dataset["joint_s"], [CLUMP_AT, 80.0, 170.0, FLOAT_AT])
    assert list(dataset["joint_kind"].values) == ["mass", "joint", "joint", "float"]
    assert list(dataset["joint_name"].values) == ["clump", "joint 0-1", "joint 1-2", "float 1"]
    positions = np.column_stack([dataset[f"joint_{axis}"].values for axis in "xyz"])
    np.testing.assert_array_equal(positions, [j.position for j in line.joints])
    for side in ("tension_below", "tension_above"):
        np.testing.assert_array_equal(dataset[side], [getattr(j, side) for j in line.joints])


def test_every_new_variable_is_labelled_from_the_table(dataset):
    for name, variable in dataset.variables.items():
        assert variable.attrs == VARIABLES[name].attrs(), name
    assert dataset["joint_x"].attrs["units"] == "m"
    assert dataset["tension_below"].attrs["units"] == "N"


@pytest.mark.parametrize("which", ["turned", "solved", "planar"])
def test_dataset_round_trips_through_netcdf(request, which, tmp_path):
    """Joints (strings included) and the touchdown come back; floats bit for bit. The
    uniform line has an empty ``joint`` dimension, which the file keeps."""
    dataset = request.getfixturevalue(which).to_dataset()
    back = read_netcdf(write_netcdf(dataset, tmp_path / "line.nc"))
    xr.testing.assert_identical(back, dataset)
    for name, variable in dataset.data_vars.items():
        if variable.dtype.kind == "f":
            assert back[name].values.tobytes() == variable.values.tobytes(), name
    assert back.sizes["joint"] == (0 if which == "planar" else 4)


def test_a_uniform_planar_line_dataset(planar):
    """No joints, y = 0 (the case's ends), the tangent (cos angle, 0, sin angle)."""
    dataset = planar.to_dataset()
    assert dataset.sizes["joint"] == 0 and set(dataset["section"].values) == {0}
    np.testing.assert_array_equal(dataset["y"], 0.0)
    np.testing.assert_allclose(dataset["tangent_x"], np.cos(planar.angle), rtol=1e-15)
    np.testing.assert_array_equal(dataset["tangent_y"], 0.0)
    assert float(dataset["touchdown_x"]) == pytest.approx(planar.at(planar.length_on_seabed)[0, 0])


def test_a_line_off_the_seabed_has_no_touchdown():
    dataset = cb.statics(cb.load_case(EXAMPLES / "hopland_HA_0.566.toml")).to_dataset()
    assert all(math.isnan(float(dataset[f"touchdown_{axis}"])) for axis in "xyz")


# ----------------------------------------------------------------------------- JSON, text
def test_json_summary_keeps_the_keys_and_adds_the_joints(line):
    summary = statics_summary(line)
    old = line.summary()
    assert {key: summary[key] for key in old} == old
    assert set(summary) == set(old) | {"layback_y", "joints"}
    assert summary["layback_y"] == line.layback_y
    s = [joint["s"] for joint in summary["joints"]]
    assert s == sorted(s) == [CLUMP_AT, 80.0, 170.0, FLOAT_AT]  # bottom to top
    for record, joint in zip(summary["joints"], line.joints, strict=True):
        assert {"s", "x", "y", "z", "tension"} <= set(record)
        assert [record[axis] for axis in "xyz"] == list(joint.position)
        assert record["tension"] == max(joint.tension_below, joint.tension_above)
    json.dumps(summary)  # plain JSON


def test_cli_json_text_and_file_of_a_composite_line_in_3d(solved, tmp_path):
    """``cablebody statics`` on the case file of the composite line: the JSON is the
    Python answer's, joints bottom to top; the text is the summary; the file's joints are
    the result's."""
    path = tmp_path / "composite.toml"
    path.write_text(to_toml(composite_data()))
    runner = CliRunner()
    result = runner.invoke(app, ["statics", str(path), "--json", "--out", str(tmp_path / "a.nc")])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data == json.loads(json.dumps(statics_summary(solved)))
    assert [joint["s"] for joint in data["joints"]] == [CLUMP_AT, 80.0, 170.0, FLOAT_AT]
    assert data["layback_y"] == pytest.approx(200.0 * math.sin(HEADING), abs=SOLVER_RTOL * 200)
    written = read_netcdf(tmp_path / "a.nc")
    assert list(written["joint_name"].values) == [joint["name"] for joint in data["joints"]]
    text = runner.invoke(app, ["statics", str(path)]).stdout
    assert text == format_summary(solved, path) + "\n"


def test_text_summary_has_a_table_of_joints(line):
    text = format_summary(line, "case.toml")
    lines = text.splitlines()
    first = lines.index("  joints and attachments, bottom to top:")
    header, *rows = lines[first + 1 :]
    assert header.split()[:2] == ["name", "kind"] and "T below (N)" in header
    assert len(rows) == 4
    for row, joint in zip(rows, line.joints, strict=True):
        assert row.strip().startswith(joint.name)
        numbers = [float(v) for v in row.split()[-6:]]
        expected = [joint.s, *joint.position, joint.tension_below, joint.tension_above]
        np.testing.assert_allclose(numbers, expected, rtol=5e-6, atol=5e-6)  # 6 digits
    (lateral,) = [text_line for text_line in lines if "layback y" in text_line]
    assert float(lateral.split()[2]) == pytest.approx(line.layback_y, rel=1e-5)
    (touchdown,) = [text_line for text_line in lines if "touchdown" in text_line]
    point = touchdown.split(")", 1)[1].removesuffix(" m").split(",")
    np.testing.assert_allclose([float(v) for v in point], line.touchdown, rtol=5e-6)


def test_html_shows_the_joints(line):
    markup = line._repr_html_()
    for joint in line.joints:
        assert f">{joint.name}<" in markup
    assert ">layback_y<" in markup and ">tension_below<" in markup


# ----------------------------------------------------------------------------- plots
def marker_lines(ax) -> dict:
    """The joint markers on ``ax``, by legend label."""
    labels = {style.label for style in plots.JOINT_STYLES.values()}
    return {drawn.get_label(): drawn for drawn in ax.get_lines() if drawn.get_label() in labels}


def drawn_points(drawn) -> np.ndarray:
    """The points of a Line2D (or 3D line), shape (n, 2 or 3)."""
    if hasattr(drawn, "get_data_3d"):
        return np.column_stack(drawn.get_data_3d())
    return np.column_stack(drawn.get_data())


@pytest.mark.parametrize("kind", ["shape", "plan", "3d"])
def test_every_view_marks_each_joint_once_by_kind(line, kind):
    ax = plots.plot(line, ax=Figure(), kind=kind)
    found = marker_lines(ax)
    for joint_kind, style in plots.JOINT_STYLES.items():
        count = sum(joint.kind == joint_kind for joint in line.joints)
        if count == 0:
            assert style.label not in found
            continue
        marker = found[style.label]
        assert len(marker.get_xdata()) == count and marker.get_marker() == style.marker
    assert sum(len(marker.get_xdata()) for marker in found.values()) == len(line.joints)
    # The points are 30 m apart or more, beyond the names' spacing: each is named.
    names = [text.get_text().strip() for text in ax.texts]
    assert sorted(names) == sorted(j.name for j in line.joints)
    assert "touchdown" in [drawn.get_label() for drawn in ax.get_lines()]
    assert ax.get_legend() is not None


def test_close_points_keep_their_markers_and_attachments_keep_their_names():
    """The depressor of the two-body tow sits on the joint between its two sections: both
    are marked, and the point is named after the depressor. The lazy wave's twelve floats,
    10 m apart on a line some 400 m across, are all marked, but not all named."""
    tow = cb.statics(cb.load_case(EXAMPLES / "depressor_towfish.toml"))
    (depressor,) = [j for j in tow.joints if j.kind == "body"]
    assert [j.s for j in tow.joints if j.kind == "joint"] == [depressor.s]
    ax = plots.plot_shape(tow, ax=Figure())
    assert set(marker_lines(ax)) == {"section joint", "mid-line body"}
    assert [text.get_text().strip() for text in ax.texts] == [depressor.name]
    waves = cb.statics(cb.load_case(EXAMPLES / "lazy_wave_floats.toml"))
    ax = plots.plot_shape(waves, ax=Figure())
    floats = [j for j in waves.joints if j.kind == "float"]
    assert len(marker_lines(ax)["float"].get_xdata()) == len(floats) == 12
    assert 1 <= len(ax.texts) < len(floats)


def test_markers_have_distinct_shapes_per_kind():
    markers = [style.marker for style in plots.JOINT_STYLES.values()]
    assert len(set(markers)) == len(markers) == 4


#: Which line, and how close to the planar closed form it is (m, or rad for angles): the
#: round-off of the turn for the double, the solver's tolerance for the solve.
AGAINST_PLANAR = [("turned", 1e-9), ("solved", SOLVER_RTOL * 200.0)]


@pytest.mark.parametrize(("which", "atol"), AGAINST_PLANAR)
def test_the_elevation_of_a_turned_line_is_the_planar_elevation(request, planar, which, atol):
    """Drawn against the horizontal distance from the anchor towards the fairlead, the
    turned line is the planar one shifted to start at 0."""
    ax = plots.plot_shape(request.getfixturevalue(which), ax=Figure())
    (lines,) = [c for c in ax.collections if isinstance(c, LineCollection)][:1]
    points = np.concatenate([segment[:1] for segment in lines.get_segments()])
    np.testing.assert_allclose(points[:, 0], (planar.x - planar.x[0])[:-1], atol=atol)
    np.testing.assert_allclose(points[:, 1], planar.z[:-1], atol=atol)
    assert "horizontal distance" in ax.get_xlabel()
    clump = marker_lines(ax)["clump weight"]
    expected = planar.at(CLUMP_AT)[0, 0] - planar.x[0]
    np.testing.assert_allclose(clump.get_xdata(), [expected], atol=atol)
    levels = {line.get_label(): set(line.get_ydata()) for line in ax.get_lines()}
    assert levels["seabed"] == {-80.0}  # the anchor's z (the third value of the point)


def test_a_planar_line_keeps_x_as_its_abscissa(planar):
    ax = plots.plot_shape(planar, ax=Figure())
    (lines,) = ax.collections[:1]
    np.testing.assert_array_equal(lines.get_segments()[0][:, 0], planar.x[:2])
    assert ax.get_xlabel() == "x (m)"


def test_plan_and_3d_views_draw_the_positions(line):
    plan = plots.plot(line, ax=Figure(), kind="plan")
    (lines,) = plan.collections[:1]
    starts = np.concatenate([segment[:1] for segment in lines.get_segments()])
    np.testing.assert_array_equal(starts, np.column_stack([line.x, line.y])[:-1])
    assert (plan.get_xlabel(), plan.get_ylabel()) == ("x (m)", "y (m)")
    view = plots.plot(line, ax=Figure(), kind="3d")
    assert view.name == "3d" and view.get_zlabel() == "z (m, up)"
    (lines,) = [c for c in view.collections if isinstance(c, Line3DCollection)]
    starts = np.array([segment[0] for segment in lines._segments3d])
    np.testing.assert_array_equal(starts, np.column_stack([line.x, line.y, line.z])[:-1])
    clump = marker_lines(view)["clump weight"]
    np.testing.assert_array_equal(drawn_points(clump)[0], line.joints[0].position)


def test_the_3d_view_refuses_a_flat_axes(turned):
    with pytest.raises(TypeError, match=r"projection='3d'"):
        plots.plot_3d(turned, ax=Figure().add_subplot())


@pytest.mark.parametrize(("which", "panels"), [("planar", 3), ("turned", 4)])
def test_the_overview_adds_the_plan_view_when_not_planar(request, which, panels):
    result = request.getfixturevalue(which)
    axes = plots.plot(result, ax=Figure(), kind="overview", title="the_case")
    assert len(axes) == panels
    if panels == 4:
        assert axes[1].get_ylabel() == "y (m)"
    assert axes[-1].get_xlabel() == "arc length from the bottom end (m)"


def test_tension_panel_marks_the_tension_on_both_sides_of_each_joint(line):
    tension_ax, _ = plots.plot(line, ax=Figure(), kind="tension")
    found = {drawn.get_label(): drawn for drawn in tension_ax.get_lines()}
    joint = found["section joint (tension below and above)"]
    joints = [j for j in line.joints if j.kind == "joint"]
    np.testing.assert_array_equal(joint.get_xdata(), [j.s for j in joints for _ in "ab"])
    np.testing.assert_array_equal(
        joint.get_ydata(), [t for j in joints for t in (j.tension_below, j.tension_above)]
    )


@pytest.mark.parametrize(("which", "atol"), AGAINST_PLANAR)
def test_angles_of_a_line_in_3d_are_inclination_and_heading(request, planar, which, atol):
    """Turned by 30 deg, the line's heading in plan is 30 deg wherever it runs towards the
    fairlead (+x before the turn; the grounded part and the catenary both do), and its
    inclination is the planar angle (which is below 90 deg here)."""
    assert np.all(np.cos(planar.angle) > 0.0)
    _, angle_ax = plots.plot(request.getfixturevalue(which), ax=Figure(), kind="tension")
    lines = {drawn.get_label(): drawn for drawn in angle_ax.get_lines()}
    heading = lines["heading in plan (from +x to +y)"].get_ydata()
    np.testing.assert_allclose(heading, 30.0, atol=math.degrees(atol))
    inclination = lines["inclination from horizontal"].get_ydata()
    np.testing.assert_allclose(inclination, np.degrees(planar.angle), atol=math.degrees(atol))
    assert angle_ax.get_legend() is not None


def test_unknown_kind_is_one_line_naming_the_kinds(turned):
    with pytest.raises(ValueError, match="kind must be one of") as error:
        plots.plot(turned, ax=Figure(), kind="side")
    message = str(error.value)
    assert "\n" not in message and "plan" in message and "3d" in message


@pytest.mark.parametrize("kind", list(plots.PLOTS))
def test_every_kind_follows_the_axes_contract(turned, kind):
    """``ax=None``: a pyplot figure; Axes (one view) or an array of them come back."""
    value = plots.plot(turned, kind=kind)
    axes = [value] if isinstance(value, Axes) else list(value)
    assert plt.fignum_exists(axes[0].figure.number)
