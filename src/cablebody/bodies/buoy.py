"""A floating buoy in surge, heave and pitch (Breslin 1974, eqs 38-41 and 83-85).

The buoy's degrees of freedom are ``q = (x, z, theta)``: surge (m, along +x), heave (m, up)
and pitch (rad, a right-handed rotation about +y, which turns +z towards +x), about its
centre of mass. Its equations of motion at frequency ``omega`` (``exp(i omega t)``) are

    [-omega^2 (M + A(omega)) + i omega B(omega) + C] q = F(omega) a + Q_cable,

with ``M`` the mass matrix, ``A`` the added mass, ``B`` the radiation (and any linear)
damping, ``C`` the hydrostatic stiffness, ``F`` the wave exciting force per unit wave
amplitude ``a``, and ``Q_cable`` the generalised force of the mooring cable attached at
``(x_c, z_c)`` from the centre of mass. ``A``, ``B`` and ``F`` are constant or tabulated in
frequency (linear interpolation, held at the ends of the table).

Units of the 3 x 3 matrices, rows and columns in the order (surge, heave, pitch): N/m,
N/m and N m/rad on the diagonal of ``C``; kg, kg and kg m^2 on that of ``M + A``; mixed
(kg m, N/rad) off it. ``F`` is in N/m, N/m and N m/m.

A capytaine hydrodynamic dataset can be read with :meth:`Buoy.from_capytaine`, which
calls :func:`cablebody.io.capytaine.buoy_from_capytaine`: the reading lives in ``io/``,
and this module imports neither xarray nor capytaine.
"""

from __future__ import annotations

import itertools

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator

from ..settings.frequency import AngularFrequency
from ..units import Length, Mass, MomentOfInertia

__all__ = ["Buoy", "MatrixTable", "VectorTable"]

Matrix3 = tuple[tuple[float, float, float], tuple[float, float, float], tuple[float, float, float]]
Vector3 = tuple[float, float, float]
_ZERO3 = ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
_MODEL = ConfigDict(extra="forbid", frozen=True)


class MatrixTable(BaseModel):
    """A 3 x 3 matrix tabulated in frequency: ``omega`` (ascending) and one matrix each."""

    model_config = _MODEL

    omega: tuple[AngularFrequency, ...]
    values: tuple[Matrix3, ...]

    @model_validator(mode="after")
    def _check(self):
        _check_table(self.omega, self.values)
        return self

    def at(self, omega: np.ndarray) -> np.ndarray:
        return _interpolate(self.omega, np.asarray(self.values, float), omega)


class VectorTable(BaseModel):
    """A complex 3-vector tabulated in frequency: ``omega``, ``real`` and ``imag`` rows."""

    model_config = _MODEL

    omega: tuple[AngularFrequency, ...]
    real: tuple[Vector3, ...]
    imag: tuple[Vector3, ...]

    @model_validator(mode="after")
    def _check(self):
        _check_table(self.omega, self.real)
        _check_table(self.omega, self.imag)
        return self

    def at(self, omega: np.ndarray) -> np.ndarray:
        values = np.asarray(self.real, float) + 1j * np.asarray(self.imag, float)
        return _interpolate(self.omega, values, omega)


class Excitation(BaseModel):
    """A constant complex exciting force per unit wave amplitude, ``real + i imag``."""

    model_config = _MODEL

    real: Vector3 = (0.0, 0.0, 0.0)
    imag: Vector3 = (0.0, 0.0, 0.0)

    def at(self, omega: np.ndarray) -> np.ndarray:
        value = np.asarray(self.real, float) + 1j * np.asarray(self.imag, float)
        return np.broadcast_to(value, (np.size(omega), 3)).copy()


def _check_table(omega, values) -> None:
    if len(omega) != len(values) or len(omega) < 1:
        raise ValueError(
            f"a table needs one value per frequency (got {len(omega)} and {len(values)})"
        )
    if any(b <= a for a, b in itertools.pairwise(omega)):
        raise ValueError("the table's 'omega' must be strictly ascending")


def _interpolate(table_omega, values: np.ndarray, omega: np.ndarray) -> np.ndarray:
    omega = np.atleast_1d(np.asarray(omega, float))
    grid = np.asarray(table_omega, float)
    flat = values.reshape(len(grid), -1)
    columns = [np.interp(omega, grid, flat[:, j].real) for j in range(flat.shape[1])]
    if np.iscomplexobj(flat):
        columns = [c + 1j * np.interp(omega, grid, flat[:, j].imag) for j, c in enumerate(columns)]
    return np.stack(columns, axis=-1).reshape(omega.size, *values.shape[1:])


class Buoy(BaseModel):
    """A buoy on the top end of a mooring line (``[buoy]`` in a case file).

    Parameters
    ----------
    mass : kg
    pitch_inertia : kg m^2
        About the centre of mass (``I_yy``).
    added_mass : 3 x 3 matrix or table, SI
    damping : 3 x 3 matrix or table, SI (default zero)
    hydrostatic : 3 x 3 matrix, SI
        Restoring matrix of the free-floating buoy (no cable: the cable's own static
        stiffness is the zero-frequency limit of its force operators).
    excitation : ``{real, imag}`` or a table
        Wave exciting force per unit wave amplitude, N/m and N m/m.
    attachment : (x_c, z_c), m
        Cable attachment relative to the centre of mass (Breslin's ``x_c, z_c``; ``z_c``
        negative below it).
    """

    model_config = _MODEL

    mass: Mass = Field(gt=0)
    pitch_inertia: MomentOfInertia = Field(default=0.0, ge=0)
    added_mass: Matrix3 | MatrixTable = _ZERO3
    damping: Matrix3 | MatrixTable = _ZERO3
    hydrostatic: Matrix3 = _ZERO3
    excitation: Excitation | VectorTable = Excitation()
    attachment: tuple[Length, Length] = (0.0, 0.0)

    def _matrix(self, value, omega: np.ndarray) -> np.ndarray:
        if isinstance(value, MatrixTable):
            return value.at(omega)
        return np.broadcast_to(np.asarray(value, float), (omega.size, 3, 3)).copy()

    def mass_matrix(self) -> np.ndarray:
        """``diag(m, m, I_yy)``, shape (3, 3)."""
        return np.diag([self.mass, self.mass, self.pitch_inertia])

    def matrices(self, omega) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """``(M + A, B, C, F)`` at the frequencies ``omega`` (rad/s, shape (n,)).

        Returns arrays of shapes (n, 3, 3), (n, 3, 3), (n, 3, 3) and (n, 3) (complex).
        """
        omega = np.atleast_1d(np.asarray(omega, float))
        inertia = self.mass_matrix()[None] + self._matrix(self.added_mass, omega)
        damping = self._matrix(self.damping, omega)
        stiffness = np.broadcast_to(np.asarray(self.hydrostatic, float), (omega.size, 3, 3))
        return inertia, damping, stiffness.copy(), self.excitation.at(omega)

    def kinematics(self) -> np.ndarray:
        """``G`` (2 x 3): attachment-point displacement ``(dx, dz) = G q``.

        A pitch ``theta`` moves the point ``(x_c, z_c)`` by ``theta (z_c, -x_c)``.
        """
        x_c, z_c = self.attachment
        return np.array([[1.0, 0.0, z_c], [0.0, 1.0, -x_c]])

    @classmethod
    def from_capytaine(
        cls,
        dataset,
        mass: float,
        pitch_inertia: float,
        attachment=(0.0, 0.0),
        hydrostatic=None,
        wave_direction: float = 0.0,
    ) -> Buoy:
        """A buoy from a capytaine hydrodynamic dataset (``capytaine.assemble_dataset``).

        A thin convenience for :func:`cablebody.io.capytaine.buoy_from_capytaine` (imported
        when called, so this module imports no xarray): the parameters, units and errors
        are documented there, once.
        """
        from ..io.capytaine import buoy_from_capytaine

        buoy = buoy_from_capytaine(
            dataset,
            mass=mass,
            pitch_inertia=pitch_inertia,
            attachment=attachment,
            hydrostatic=hydrostatic,
            wave_direction=wave_direction,
        )
        return buoy if cls is Buoy else cls(**dict(buoy))
