"""Bodies at the end of a cable: towed bodies, kites, balloons, buoys."""

from .body import Body

__all__ = ["Body"]
