"""Bodies at the end of a cable: towed bodies, kites, balloons, buoys."""

from .body import Body
from .derivatives import StabilityDerivatives
from .rigid import Inertia, RigidBody

__all__ = ["Body", "Inertia", "RigidBody", "StabilityDerivatives"]
