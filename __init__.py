"""QGIS plugin entry point: QGIS (and qgis_process, with ``iface=None``) calls ``classFactory``."""


def classFactory(iface):
    from .plugin.plugin import UavCoveragePlugin

    return UavCoveragePlugin(iface)
