"""Old import path of :mod:`.planner`, kept for one release (0.2): import from there instead."""
import warnings

from .planner import *  # noqa: F403 (the whole public interface, as before)

warnings.warn("uavcoverage.plugin.core.solve moved to uavcoverage.plugin.core.planner; "
              "the old path goes in 0.3", DeprecationWarning, stacklevel=2)
