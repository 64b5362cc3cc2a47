"""Make the repository importable as the package ``uavcoverage``, as QGIS sees the plugin.

The repository root *is* the plugin package (QGIS names it by its folder). A clone can have
any folder name, so tests stage a link ``.build/pkgroot/uavcoverage`` → repository root and
import everything through it: ``from uavcoverage.plugin.core import …``.
"""

import os
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
PACKAGE = "uavcoverage"


def _stage_package() -> Path:
    root = REPO / ".build" / "pkgroot"
    link = root / PACKAGE
    root.mkdir(parents=True, exist_ok=True)
    if not link.is_symlink():
        if link.exists():
            raise RuntimeError(f"{link} exists and is not a link to the repository")
        os.symlink(REPO, link, target_is_directory=True)
    return root


_root = str(_stage_package())
if _root not in sys.path:
    sys.path.insert(0, _root)

try:  # every property test derandomised: the same examples on every run, so CI is repeatable
    from hypothesis import settings as _hypothesis_settings
except ImportError:  # pragma: no cover - hypothesis is a test requirement; without it no property test runs
    pass
else:
    _hypothesis_settings.register_profile("repeatable", derandomize=True, database=None)
    _hypothesis_settings.load_profile("repeatable")
