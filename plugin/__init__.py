"""UAV Coverage Planner: the method (``core``) and its QGIS Processing front end (``processing``)."""
