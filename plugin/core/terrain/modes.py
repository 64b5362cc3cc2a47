"""``TERRAIN_MODE``'s choices, with no third-party import (the algorithms declare them even without numpy)."""

TERRAIN_MODES = ("flat", "row", "follow")
"""0 one altitude above the base (the flat-ground plan), 1 one altitude above sea level per row, from the
highest ground under its footprint, 2 terrain following, ``ALTITUDE`` above the DEM along each row."""
FLAT, ROW, FOLLOW = TERRAIN_MODES
