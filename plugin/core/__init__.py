"""The method of Avellar et al. (Sensors 2015) on plain Python values, without QGIS.

Modules: ``camera`` (eq. 1), ``decomposition`` (eqs. 2–4), ``graph`` (§3.1 nodes and costs),
``fleet`` (eq. 7 setup delays), ``milp`` (eqs. 5–16), ``solve`` (balancing, diagnostics),
``plan`` and ``validate`` (the result and its independent check), ``export`` (KML, mission files).
Import them directly, e.g. ``from uavcoverage.plugin.core.solve import plan_mission``; nothing is
imported here, so the pure-stdlib pieces stay usable when a third-party package is missing.
"""
