"""The method of Avellar et al. (Sensors 2015) on plain Python values, without QGIS.

The layers and what each may import are drawn in the README ("Architecture"). Import modules
directly, e.g. ``from uavcoverage.plugin.core.planner import plan_mission``; nothing is imported
here, so the pure-stdlib pieces stay usable when a third-party package is missing.
"""
