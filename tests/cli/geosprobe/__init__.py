"""A test-only plugin: one algorithm, ``geosprobe:ring``, reports how shapely reads a 2-D triangle's ring.

With two GEOS series in one process, shapely's extension binds most GEOS functions to QGIS's library
and the newest ones to its own copy: the ring then reports an M dimension and NaN coordinates. The
probe imports shapely only inside the algorithm, as late as the plugin's own code does.
"""
import json

from qgis.core import (
    QgsApplication,
    QgsProcessingAlgorithm,
    QgsProcessingOutputString,
    QgsProcessingProvider,
)


class RingProbe(QgsProcessingAlgorithm):
    def name(self):
        return "ring"

    def displayName(self):
        return "Ring probe"

    def createInstance(self):
        return RingProbe()

    def initAlgorithm(self, config=None):
        self.addOutput(QgsProcessingOutputString("REPORT", "What shapely read"))

    def processAlgorithm(self, parameters, context, feedback):
        import shapely
        from shapely.geometry import Polygon

        ring = Polygon([(0, 0), (1, 0), (1, 1)]).exterior
        report = {
            "coords": [list(point) for point in ring.coords],
            "has_z": bool(shapely.has_z(ring)),
            "has_m": bool(shapely.has_m(ring)) if hasattr(shapely, "has_m") else None,
            "shapely_geos": list(shapely.geos_version),
        }
        return {"REPORT": json.dumps(report)}


class ProbeProvider(QgsProcessingProvider):
    def id(self):
        return "geosprobe"

    def name(self):
        return "GEOS probe"

    def loadAlgorithms(self):
        self.addAlgorithm(RingProbe())


class ProbePlugin:
    def __init__(self, iface):
        self.provider = None

    def initProcessing(self):
        self.provider = ProbeProvider()
        QgsApplication.processingRegistry().addProvider(self.provider)

    def initGui(self):
        self.initProcessing()

    def unload(self):
        QgsApplication.processingRegistry().removeProvider(self.provider)


def classFactory(iface):
    return ProbePlugin(iface)
