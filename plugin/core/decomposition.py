"""Old import path of :mod:`.geometry.decomposition`, kept for one release (0.2): import from
there instead."""
import warnings

from .geometry.decomposition import *  # noqa: F403 (the whole public interface, as before)

warnings.warn("uavcoverage.plugin.core.decomposition moved to "
              "uavcoverage.plugin.core.geometry.decomposition; the old path goes in 0.3",
              DeprecationWarning, stacklevel=2)
