"""Streaming runs to FlightGear: FGNetFDM packets over UDP from any Simulation."""

from .fgnet import FDMCodec  # noqa: F401
from .flightgear import FlightGearStream, StreamError, parse_address, streaming  # noqa: F401
from .ctrls import decode_ctrls, encode_ctrls  # noqa: F401
from .pilot import PILOT_MAPS, PilotInput  # noqa: F401
