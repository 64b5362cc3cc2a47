<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="pt_BR" sourcelanguage="en">
  <context>
    <name>uavcoverage</name>
    <message>
      <source>INPUT has no polygon with an area: every geometry is empty, null or of zero area. Choose a polygon layer (or select at least one polygon).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Feature {index} had an invalid geometry ({reason}); it was repaired.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>ALTITUDE must be more than 0 m above the ground.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>SENSOR_WIDTH must be more than 0 mm (the camera sensor's width).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>FOCAL_LENGTH must be more than 0 mm (the lens focal length).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>SENSOR_HEIGHT must be more than 0 mm, or left empty.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>IMAGE_WIDTH must be more than 0 pixels, or left empty.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>{parameter} must be from 0 to less than 100 % (it is {value}).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>The INPUT area is empty: select or draw at least one polygon.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>The INPUT area lies outside what its CRS can transform; check the layer's CRS.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>The CRS of the INPUT layer is not understood ({reason}); assign the layer a valid CRS.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>The image footprint must be more than 0 m wide: check ALTITUDE and the camera.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>No sweep line crosses the area: its parts lie between the lines. Lower ALTITUDE or SIDE_OVERLAP, or choose another SWEEP_ANGLE.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>No INPUT area was given: select a polygon layer.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>The INPUT area has coordinates that are not numbers.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>The INPUT area has no surface (zero area): give a polygon that encloses ground.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>SWEEP_ANGLE must be a number of degrees clockwise from north.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>The area needs {count:.0f} rows with a {footprint:.1f} m wide image footprint, more than the limit of {limit}. A higher ALTITUDE, less SIDE_OVERLAP or a smaller area fixes it.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>AREA_MODE must be "exact" or "hull", not "{mode}".</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>The area is only {width:.1f} m wide across the rows, no more than one image strip ({strip:.1f} m with the side overlap): one row covers it.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>The INPUT area must be a polygon, not a {kind}.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>The area's geometry was invalid ({reason}); it was repaired.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>{count} UAV(s), mission time {minutes:.1f} min. UAV Coverage Planner.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Base</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Survey area</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Row {row} start, camera on</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>UAV {k} — {name}</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Route of {name}</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Launch: {minutes:.1f} min after the start of the mission</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Landing: {minutes:.1f} min</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Flight time: {minutes:.1f} min</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Battery use: {percent:.0f} %</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Length: {km:.2f} km</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Rows in flight order: {rows}</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Row {row} end, camera off</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>ETA: {minutes:.1f} min</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Altitude: {metres:.1f} m above the launch point</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>{name} covers no row: there is no mission to write.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>{name} has no flight time or length, so its cruise speed is unknown: give the speed.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>mission</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Could not write {path} ({reason}). Choose a folder that exists and that you may write to.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Point ({lon}, {lat}) is not a WGS84 longitude/latitude in degrees: reproject to EPSG:4326 before exporting.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>An area ring needs at least three distinct corners.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Waypoint {seq} is of kind {kind}; it must be base, row_start or row_end.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Waypoint {seq} starts or ends a row but names no row.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Waypoint {seq} has no valid altitude.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>UAV numbers start at 1, got {k}.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Colour {colour} of {name} is not of the form #rrggbb.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>The route of {name} must start and end at the base.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>The route of {name} must fly each row from its row_start straight to its row_end.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>The photo trigger distance must be more than 0 m, got {value}.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>The cruise speed must be more than 0 m/s, got {value}.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>The fleet is empty: give at least one UAV.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>OPERATORS must be at least 1 (the people preparing UAVs).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>SETUP_TIME must be zero or more minutes.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>MAX_UAVS must be at least 1.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Speed of {name} must be more than 0 m/s.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Maximum flight time of {name} must be more than 0 min.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Colour {colour} is not of the form #rrggbb (for example #e41a1c).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Colour opacity must be between 0 and 255, got {alpha}.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>TIME_LIMIT must be more than 0 seconds.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>MIP_GAP must be from 0 to less than 100 %.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>The HiGHS solver is not installed: install the Python package highspy (pip install highspy), or choose the cbc SOLVER.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>The CBC solver was not found: install PuLP with its bundled CBC (pip install pulp) or put a cbc program on the PATH, or choose the highs SOLVER.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Unknown SOLVER "{name}": choose highs or cbc.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>The {solver} solver failed ({error}); try the other SOLVER.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>This algorithm needs Python packages that QGIS cannot import: {reasons}. Install them with the qpip plugin (Plugins &gt; Manage and Install Plugins &gt; qpip, then restart QGIS), or in a terminal with the Python that runs QGIS: python3 -m pip install --user {specs} "numpy&lt;2"</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>{module} {version} is too old; {spec} is needed</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>{module} is not installed ({reason})</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Compute coverage rows</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Lays out the sweep rows a camera UAV flies to cover an area (Avellar et al. 2015, §3.1): footprint L = H·l/f (eq. 1), N_l = ceil(h_min / (L·(1 − s))) rows (eq. 2) spaced d_l = h_min / N_l (eq. 3), row i at i·d_l − d_l/2 across the area (eq. 4), perpendicular to its smallest width unless a row direction is given.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>One line per row, in the layer's CRS: row_id, its graph nodes node_a = 2i and node_b = 2i + 1 (§3.1, the base is node 1), the sweep line it lies on, length, spacing and photo count.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Coverage rows</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Number of rows</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Row spacing (m)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Footprint width across track (m)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Row direction (degrees clockwise from north)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Area width across the rows (m)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Ground sample distance (cm/px)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>{count} rows spaced {spacing:.2f} m, footprint {footprint:.2f} m, rows heading {heading:.1f}°.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Plan multi-UAV coverage mission</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Plans a minimum-time coverage mission for a team of camera UAVs (Avellar et al. 2015): sweep rows from the camera, altitude and overlap (eqs. 1–4), then the routing MILP of eqs. 5–16 decides how many UAVs to launch and which rows each flies, in which order and direction, given the operators' cumulative setup time t_s·ceil(k/O) and each UAV's battery. Outputs routes at flight altitude, waypoints with times from mission start, and the rows with the UAV that flies them.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Where the UAVs take off and land (graph node 1). Pick it on the map or type 'x,y [EPSG:code]'.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>One 3-D line per launched UAV at flight altitude, base to base: launch order, name, setup, launch, flight and landing minutes from mission start, length, rows and battery use.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Every turn point in flight order: UAV, sequence, kind (base, row_start = camera on, row_end = camera off), row, altitude and time from mission start.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>The coverage rows with the UAV that flies each, its place in that UAV's route and the direction (forward = node_a to node_b).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Laying out the coverage rows (eqs. 1–4)…</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Launch point (base)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>UAV routes</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Waypoints</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Planned rows</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Mission time (min)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>UAVs launched</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Solver status</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Optimality gap (%)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>{rows} rows; solving the routing problem for up to {uavs} UAVs…</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Mission time {minutes:.2f} min with {count} UAV(s); solver status: {status}.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>SOLVER: {solver} is not available here; choose CBC, or install highspy for HiGHS.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>The plan failed its independent check: {problems}</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>UAV {k} ({name}): {rows} rows, take-off {launch:.1f} min, flight {flight:.1f} min, lands {land:.1f} min, battery {battery:.0f} %.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Canceled by user.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>{label} ({name}) must be at least {limit:g}; it is {value:g}.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>{label} ({name}) must be at most {limit:g}; it is {value:g}.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>How many UAVs can be launched at most. The optimiser chooses how many to use (eqs. 15–16): with few operators, launching more can make the mission longer.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>People preparing and launching UAVs at the same time. UAV k takes off after t_s·ceil(k/O) (eq. 7).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Minutes one operator needs to prepare and launch one UAV (batteries, GPS fix, launch): t_s.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Flight minutes one battery allows (L_k, eq. 8); setup time is not counted.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Ground speed of every UAV along rows and transits, metres per second.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Optional table, one row per UAV in launch order, with columns name, speed_ms and max_flight_min. When given it replaces UAVs available, speed and battery endurance.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Constraints 13–14: after a row, a UAV goes on to a row end on the same side (or home), never diagonally across the area, so photos are all taken flying along rows.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Iterative fixes the longest route, removes its UAV and rows and solves again for the rest, so no UAV flies useless detours (§3.2). The weighted objectives are the paper's first strategy.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>HiGHS (highspy) runs inside QGIS; CBC is the solver bundled with PuLP.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Seconds for the whole optimisation. A plan stopped by the limit is the best one found, reported with its status and gap, never called optimal.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Stop when the plan is proven within this percentage of the best possible mission time.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>UAVs available (M)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Operators (O)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Setup time per UAV (min)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Battery endurance (min)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Flight speed (m/s)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Fleet table</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Avoid crossing the area between rows</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Route balancing</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>MILP solver</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Solver time limit (s)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Accepted optimality gap (%)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>FLEET is empty: give one row per UAV, or leave it out to use UAVs available, speed and battery endurance.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Iterative: every UAV's route optimal (the paper's second strategy)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>None: only the longest route is optimised</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Weighted: mission time + ρ·(UAVs used)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Weighted: mission time + ρ·(mean UAV time)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>FLEET lacks the column(s) {columns}; it needs name, speed_ms and max_flight_min.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>FLEET row {row}: speed_ms and max_flight_min must be numbers.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>UAV Coverage Planner</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>UAV Coverage Planner {version}</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>{parameter}: the layer could not be opened.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>{parameter} has no features (or none selected while 'Selected features only' is on). Give a layer with at least one polygon.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Exact area (split rows at concavities and holes)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Convex hull (the paper)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Polygon layer of the area. Several polygons, multi-part polygons and holes are covered together in one plan. Any CRS: the geometry is worked in a local metric CRS (the layer's own when it is projected in metres, else the UTM zone of the area's centre) and written back in the layer's CRS.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Width l of the camera's image sensor across the flight direction, in millimetres (eq. 1).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Focal length f of the lens, in millimetres (the real one, not the 35 mm equivalent).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Flying height H above the ground, in metres. The footprint across track is L = H·l/f (eq. 1).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Overlap s between the images of neighbouring rows, in percent, from 0 to less than 100 (eq. 2: rows are at most L·(1 − s) apart).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Direction the rows are flown, in degrees clockwise from grid north. Leave empty for the automatic choice: rows perpendicular to the area's smallest width, the fewest rows and turns (§3.1). Set it to fly into the wind or along crop rows.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Exact: each sweep line is clipped to the real area, so concave areas and holes give split rows that never leave the area. Convex hull: the paper's method, a non-convex area is flown as its hull.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Height of the image sensor along the flight direction, in millimetres. With it the plan knows the along-track footprint, the photo spacing and the photo count.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Image width in pixels across track; with it the ground sample distance (GSD) is reported.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Overlap between consecutive photos along a row, in percent; sets the camera trigger distance (along-track footprint × (1 − front overlap)) when the sensor height is known.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Safety limit: an area, altitude and overlap that would make more rows than this stop with a message instead of planning for hours.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Area to cover</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Sensor width (mm)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Focal length (mm)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Flight altitude above ground (m)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Side overlap (%)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Area mode</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Sensor height (mm)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Image width (px)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Front overlap (%)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <source>Maximum number of rows</source>
      <translation type="unfinished" />
    </message>
  </context>
</TS>