r"""A moored body's six-degree-of-freedom response to waves, with its mooring's impedance.

The body's linear equations in regular waves ``Re(a e^{i omega t})``, its reference point's
motion and small rotations ``x`` (earth frame, the statics' coordinates), are

.. math::

    \left[-\omega^2 (M + A(\omega)) + i\omega B(\omega) + C + K(\omega)\right] x = F(\omega)\,a ,

with ``M`` the rigid body's mass matrix about the reference point (mass, centre of gravity
``c`` turned by the equilibrium attitude, inertia about it moved by the parallel-axis
rule), ``A``, ``B`` and ``F`` a radiation-diffraction solver's added mass, damping and
exciting force per metre of wave amplitude (a Capytaine dataset: its ``Surge`` ... ``Yaw``
dofs about the body's reference point; conjugated from Capytaine's ``exp(-i omega t)``),
``C`` the body's own restoring at its equilibrium (waterplane, and the weight's and
buoyancy's moments as their levers turn: the statics' matrices without the lines), and
``K(omega)`` the mooring's dynamic stiffness (:func:`cablebody.system.mooring_impedance`).

Limits: the dataset's dofs must be about the body's reference point (Capytaine's
``rotation_center``); its tables are interpolated linearly in omega and refused outside
their range; one body (the others held); the linear limits of the impedance.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .._frozen import freeze_arrays
from ..errors import InputError, NotApplicableError
from .impedance import SystemImpedance
from .model import DOF_NAMES

__all__ = ["BodyResponse", "body_response", "body_restoring", "rigid_body_mass"]

#: Capytaine's names of the six rigid-body dofs, in cablebody's order.
CAPYTAINE_DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")


@dataclass(frozen=True, eq=False)
class BodyResponse:
    """A moored body's response to regular waves, per metre of wave amplitude.

    Attributes
    ----------
    body : str
    omega : ndarray, shape (n,), rad/s
    rao : ndarray, shape (n, 6), complex
        Surge, sway, heave (m/m) and roll, pitch, yaw (rad/m) of the reference point.
    mooring_force : ndarray, shape (n, 6), complex
        The lines' force and moment on the body, ``-K(omega) x`` (N/m, N m/m).
    mass, restoring : ndarray, shape (6, 6)
        ``M`` and ``C`` (module docstring).
    impedance : SystemImpedance
    """

    body: str
    omega: np.ndarray
    rao: np.ndarray
    mooring_force: np.ndarray
    mass: np.ndarray
    restoring: np.ndarray
    impedance: SystemImpedance = field(repr=False)

    def __post_init__(self):
        freeze_arrays(self)

    def summary(self) -> dict:
        """Per frequency the six RAOs (``{"real", "imag"}``), SI."""
        return {
            "body": self.body,
            "units": {"omega": "rad/s", "rao": "m/m (x, y, z), rad/m (roll, pitch, yaw)"},
            "frequencies": [
                {
                    "omega": float(w),
                    "rao": {
                        d: {"real": float(v.real), "imag": float(v.imag)}
                        for d, v in zip(DOF_NAMES, row, strict=True)
                    },
                }
                for w, row in zip(self.omega, self.rao, strict=True)
            ],
        }

    def to_dataset(self):
        """An xarray Dataset over ``omega`` and ``dof`` (complex RAOs and mooring force)."""
        import xarray as xr

        return xr.Dataset(
            {
                "rao": (("omega", "dof"), self.rao),
                "mooring_force": (("omega", "dof"), self.mooring_force),
            },
            coords={"omega": self.omega, "dof": list(CAPYTAINE_DOFS)},
            attrs={
                "title": f"cablebody moored body response: {self.body}",
                "conventions": "exp(i omega t), per metre of wave amplitude, earth frame",
            },
        )

    def plot(self, ax=None, **kwargs):
        """The RAOs' amplitudes against omega."""
        from ..plotting._axes import single_axes

        ax = single_axes(ax)
        for i, dof in enumerate(DOF_NAMES):
            ax.plot(self.omega, np.abs(self.rao[:, i]), label=dof, **kwargs)
        ax.set_xlabel("omega (rad/s)")
        ax.set_ylabel("|RAO| (m/m, rad/m)")
        ax.set_title(f"moored {self.body!r}")
        ax.legend(fontsize="small")
        return ax


def rigid_body_mass(body, attitude) -> np.ndarray:
    """``M`` about the reference point, 6x6, earth frame: ``[[m I, -m [c]x], [m [c]x, J]]``
    with ``c = R c_G`` and ``J = R I_G R^T - m [c]x [c]x`` (parallel axes).

    Raises
    ------
    InputError
        For a body without its mass or inertia.
    """
    from .rotation import cross_matrix, rotation_matrix

    if body.mass is None or body.inertia is None:
        raise InputError(f"body {body.name!r}: its response needs its mass and inertia")
    rotation = rotation_matrix(np.asarray(attitude, float))
    lever = rotation @ np.asarray(body.center_of_gravity, float)
    cross = cross_matrix(lever)
    mass = float(body.mass)
    out = np.zeros((6, 6))
    out[:3, :3] = mass * np.eye(3)
    out[:3, 3:] = -mass * cross
    out[3:, :3] = mass * cross
    out[3:, 3:] = rotation @ np.diag(np.asarray(body.inertia, float)) @ rotation.T
    out[3:, 3:] -= mass * cross @ cross
    return out


def body_restoring(result, name: str) -> np.ndarray:
    """``C``: the body's own restoring 6x6 at the equilibrium ``result`` (waterplane, and
    the weight's and buoyancy's moments as their levers turn; not the lines): the body's
    part of the statics' Jacobian (:mod:`cablebody.system.forces`), without solving a line
    again."""
    from .forces import _body_loads, _hydrostatic_matrix, _turn_lever
    from .rotation import angular_map

    system = result.system
    body = next(b for b in system.bodies if b.name == name)
    q = np.asarray(result.body_positions[name], float)
    hydrostatic = _hydrostatic_matrix(body, system.fluid.density, system.fluid.gravity)
    turning = np.zeros((6, 6))
    for lever, load in _body_loads(system, body, q, hydrostatic, np.zeros(6)):
        _turn_lever(turning, lever, 0, load)
    mapping = np.eye(6)
    mapping[3:, 3:] = angular_map(q[3:])
    return turning @ mapping + hydrostatic


def body_response(
    impedance: SystemImpedance, hydrodynamics, body: str | None = None, wave_direction=0.0
) -> BodyResponse:
    """The body's response to regular waves with its mooring (module docstring).

    Parameters
    ----------
    impedance : SystemImpedance
        The mooring's dynamic stiffness (``cb.frequency(system, omega=...)``).
    hydrodynamics : xarray.Dataset or path
        A Capytaine dataset (``assemble_dataset``, or its NetCDF file) with
        ``added_mass``, ``radiation_damping`` and the exciting forces over the six dofs.
    body : str, optional
        Which body (the only one by default).
    wave_direction : rad
        The dataset's wave heading to take (the nearest).

    Raises
    ------
    InputError
        A dataset without the six dofs or the variables, an unknown body.
    NotApplicableError
        Frequencies of the impedance outside the dataset's.
    """
    from ..io.capytaine import _check, _merge_complex, _open, exciting_force

    result = impedance.statics
    names = impedance.bodies
    body = names[0] if body is None and len(names) == 1 else body
    if body not in names:
        raise InputError(f"body: expected one of {', '.join(names)}, got {body!r}")
    dataset, source = _open(hydrodynamics)
    dataset = _merge_complex(dataset)
    _check(dataset, source, CAPYTAINE_DOFS)
    data = dataset.sortby("omega")
    table = np.asarray(data["omega"].values, float)
    omega = impedance.omega
    if omega.min() < table[0] * (1 - 1e-9) or omega.max() > table[-1] * (1 + 1e-9):
        raise NotApplicableError(
            f"{source}: its frequencies {table[0]:.4g}-{table[-1]:.4g} rad/s do not cover "
            f"the impedance's {omega.min():.4g}-{omega.max():.4g} rad/s"
        )
    dofs = list(CAPYTAINE_DOFS)

    def matrices(name):
        values = data[name].sel(radiating_dof=dofs, influenced_dof=dofs)
        values = np.real(values.transpose("omega", "influenced_dof", "radiating_dof").values)
        return _interpolate(table, values, omega)

    force = _interpolate(table, exciting_force(data, dofs, wave_direction), omega)
    added, damping = matrices("added_mass"), matrices("radiation_damping")
    system_body = next(b for b in result.system.bodies if b.name == body)
    mass = rigid_body_mass(system_body, result.body_positions[body][3:])
    restoring = body_restoring(result, body)
    mooring = impedance.dynamic_stiffness[body]
    w = omega[:, None, None]
    matrix = -(w**2) * (mass + added) + 1j * w * damping + restoring + mooring
    rao = np.linalg.solve(matrix, force[..., None])[..., 0]
    return BodyResponse(
        body=body,
        omega=omega,
        rao=rao,
        mooring_force=-np.einsum("nij,nj->ni", mooring, rao),
        mass=mass,
        restoring=restoring,
        impedance=impedance,
    )


def _interpolate(table: np.ndarray, values: np.ndarray, omega: np.ndarray) -> np.ndarray:
    """Linear interpolation along the first axis (real and imaginary parts)."""
    flat = values.reshape(table.size, -1)
    out = np.empty((omega.size, flat.shape[1]), values.dtype)
    for k in range(flat.shape[1]):
        column = flat[:, k]
        if np.iscomplexobj(column):
            out[:, k] = np.interp(omega, table, column.real) + 1j * np.interp(
                omega, table, column.imag
            )
        else:
            out[:, k] = np.interp(omega, table, column)
    return out.reshape((omega.size, *values.shape[1:]))
