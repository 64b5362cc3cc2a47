"""Terrain from a DEM (issue 18): the ground under the rows, the heights flown over it, and the clearance.

Pure Python and numpy: the QGIS side reads the DEM (``plugin/processing/terrain_parameters.py``) and hands
the core a :class:`.dem.Terrain`, a plain callable from local-frame metres to metres above sea level. Heights
inside the plan stay metres above the base (the take-off point); the outputs add the base's ground
elevation. Equations, numbered after the flight model's (eq. 28):

- eq. 40, the height flown over a row (:mod:`.profile`): z(s) = H + g(s) − g_b above the base, g_b the
  base's ground, g the row's reference ground: the base's level (``flat``), the highest ground under the
  row's footprint (``row``), the DEM under the row sampled every ``TERRAIN_SPACING`` at most (``follow``);
- eq. 41, a change of height between two legs (:mod:`..flight.legs`): a fixed wing needs v·|Δz| / w metres
  of ground at its climb or descent rate w, circling whole turns where the way is shorter (eq. 28's rule);
  a multirotor climbs or descends |Δz| / w seconds on the spot;
- eq. 42, the fixed-wing climb envelope (:func:`.profile.climb_envelope`): over ground steeper than it can
  climb at its speed, z(s) = max_t (z_0(t) − m·|s − t|), m = min(w_c, w_d) / v, the lowest profile at
  least H above the DEM that it can fly in either direction;
- eq. 43, a multirotor's row over terrain: each piece of Δs metres and Δz of height takes
  max(Δs / v, |Δz| / w) — the pass time of eq. 22 plus Σ max(0, |Δz| / w − Δs / v);
- eq. 44, the clearance (:mod:`.clearance`): at every point of every flown line, sampled at most
  ``TERRAIN_SPACING`` apart, z + g_b − g ≥ C, C = ``MIN_CLEARANCE``; on the take-off climb and the landing
  descent, which start and end on the ground, z + g_b − g ≥ 0;
- eq. 45, the footprint the rows are laid out for (:mod:`.layout`): the least height above the highest
  ground under any row's footprint, H_min = min over the rows (z − max g across the footprint); rows and
  trigger distance come from L(H_min) (eq. 1), so the side and front overlaps hold everywhere.
"""
