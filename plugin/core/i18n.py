"""Translation hook for user-facing text raised by the pure-Python core.

The core never imports Qt. The plugin installs a translator (``QCoreApplication.translate``
under the ``uavcoverage`` context) at load time with :func:`set_translator`; without it,
:func:`tr` returns the English source text. ``scripts/update_ts.py`` extracts every literal
passed to ``tr(...)`` in the package, so the same call serves the core and the QGIS layer.
"""

from typing import Callable

_translate: Callable[[str], str] = str


def tr(text: str) -> str:
    """Translate ``text`` (a literal source string) into the user's language."""
    return _translate(text)


def set_translator(translate: Callable[[str], str]) -> None:
    """Route :func:`tr` through ``translate`` (called once by the plugin)."""
    global _translate
    _translate = translate


def tr_noop(text: str) -> str:
    """Mark a literal for translation where it is defined; translate it later with :func:`tr`."""
    return text
