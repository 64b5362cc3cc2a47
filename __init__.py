"""QGIS plugin entry point: QGIS (and qgis_process, with ``iface=None``) calls ``classFactory``."""


def classFactory(iface):  # noqa: N802 (name fixed by QGIS)
    from .plugin.plugin import UavCoveragePlugin

    return UavCoveragePlugin(iface)
