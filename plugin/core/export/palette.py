"""One colour per UAV, the same on the map layers and in every exported file.

UAV ``k`` is the k-th launched (eq. 7 numbering), so its colour follows the launch order. The colours are
bright and saturated so that routes stay readable over satellite imagery: no dark greens or browns, which
vanish over vegetation and bare soil.
"""

import re

from ..errors import PlanningError
from ..i18n import tr

PALETTE: tuple[str, ...] = (
    "#ffff00",  # yellow
    "#ff00ff",  # magenta
    "#00ffff",  # cyan
    "#ff8c00",  # orange
    "#e41a1c",  # red
    "#76ff03",  # lime
    "#2979ff",  # bright blue
    "#ff80ab",  # pink
    "#00e676",  # spring green
    "#b388ff",  # light violet
)
"""``"#rrggbb"`` colours in the order UAVs take them; UAV ``len(PALETTE) + 1`` starts again at the first."""

_HEX_COLOUR = re.compile(r"#[0-9a-fA-F]{6}")


def uav_color(k: int) -> str:
    """The ``"#rrggbb"`` colour of UAV ``k`` (1-based launch order); the palette repeats after its end."""
    if k < 1:
        raise ValueError(f"UAV numbers start at 1, got {k}")
    return PALETTE[(k - 1) % len(PALETTE)]


def is_hex_color(text: str) -> bool:
    """True for a ``"#rrggbb"`` colour (either case)."""
    return _HEX_COLOUR.fullmatch(text) is not None


def kml_color(hex_color: str, alpha: int = 255) -> str:
    """KML's ``aabbggrr`` form of ``"#rrggbb"`` with opacity ``alpha`` (0 transparent … 255 opaque)."""
    if not is_hex_color(hex_color):
        raise PlanningError(
            tr("Colour {colour} is not of the form #rrggbb (for example #e41a1c).").format(colour=hex_color))
    if not 0 <= alpha <= 255:
        raise PlanningError(tr("Colour opacity must be between 0 and 255, got {alpha}.").format(alpha=alpha))
    red, green, blue = hex_color[1:3], hex_color[3:5], hex_color[5:7]
    return f"{alpha:02x}{blue}{green}{red}".lower()
