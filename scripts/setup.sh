#!/usr/bin/env bash
# Idempotent set-up for `make demo` / `make test` on Debian 12, 13 and sid:
#   1. QGIS from Debian's packages when /usr/bin/python3 cannot import qgis.core (as root; else say what to install);
#   2. .venv built from the QGIS Python with --system-site-packages;
#   3. the pinned Python dependencies (numpy kept below 2 for the system GDAL);
#   4. a shapely on the GEOS series QGIS runs on (one GEOS in the process): Debian's python3-shapely where
#      it is 2 or newer, else the wheels that bundle QGIS's GEOS series; checked at the end, fixed if not.
# Quick when already done: each step checks before it acts.
set -euo pipefail
cd "$(dirname "$0")/.."

# coinor-cbc: the CBC program PuLP 4 no longer bundles (the tests run both solvers).
DEBIAN_PACKAGES="qgis python3-qgis qgis-providers python3-venv python3-pip qttools5-dev-tools coinor-cbc"
QGIS_PYTHON=/usr/bin/python3

missing_packages() {
    local missing=""
    for pkg in $DEBIAN_PACKAGES; do
        dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "ok installed" || missing="$missing $pkg"
    done
    echo "$missing"
}

if ! "$QGIS_PYTHON" -c "import qgis.core" >/dev/null 2>&1 || [ -n "$(missing_packages)" ]; then
    need="$(missing_packages)"
    if [ "$(id -u)" -ne 0 ]; then
        echo "QGIS (or a tool the tests need) is missing. As root, run:" >&2
        echo "    apt-get update && apt-get install -y$need" >&2
        exit 1
    fi
    echo "Installing from Debian packages:$need"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $need >/dev/null
fi

stamp=.venv/.requirements-dev.stamp
if [ ! -x .venv/bin/python ] || ! .venv/bin/python -c "import qgis.core" >/dev/null 2>&1; then
    rm -rf .venv
    "$QGIS_PYTHON" -m venv --system-site-packages .venv
fi
if [ ! -f "$stamp" ] || [ requirements-dev.txt -nt "$stamp" ]; then
    .venv/bin/python -m pip install -q --disable-pip-version-check -r requirements-dev.txt
    touch "$stamp"
fi

# PROJ data for Debian's pyproj (Debian 13 and later): it looks under sys.prefix, which in a venv is the
# venv. Point it at the system's data, for this venv only, when it finds none (a pip wheel carries its own).
if ! .venv/bin/python -c "import pyproj.datadir as d; d.get_data_dir()" >/dev/null 2>&1 && [ -f /usr/share/proj/proj.db ]; then
    site=$(.venv/bin/python -c "import sysconfig; print(sysconfig.get_paths()['purelib'])")
    echo "import os; os.environ.setdefault('PROJ_DATA', '/usr/share/proj')" > "$site/uavcoverage-proj-data.pth"
fi

# One GEOS in the process: QGIS loads its GEOS into the global symbol scope, so shapely must be built on
# the same major.minor (README, "Shapely and GEOS").
qgis_geos=$("$QGIS_PYTHON" -c "from qgis.core import Qgis; print(Qgis.geosVersion())")
shapely_ok() { .venv/bin/python scripts/shapely_requirement.py check "$qgis_geos" >/dev/null 2>&1; }
if ! shapely_ok; then
    debian_shapely=$(apt-cache policy python3-shapely 2>/dev/null | sed -n 's/^ *Candidate: *//p')
    if [[ "$debian_shapely" =~ ^[0-9] ]] && dpkg --compare-versions "$debian_shapely" ge 2; then
        if ! dpkg-query -W -f='${Status}' python3-shapely 2>/dev/null | grep -q "ok installed"; then
            [ "$(id -u)" -eq 0 ] || { echo "As root, run: apt-get install -y python3-shapely" >&2; exit 1; }
            DEBIAN_FRONTEND=noninteractive apt-get install -y -qq python3-shapely >/dev/null
        fi
        .venv/bin/python -m pip uninstall -q -y shapely >/dev/null 2>&1 || true
    elif spec=$(.venv/bin/python scripts/shapely_requirement.py spec "$qgis_geos"); then
        .venv/bin/python -m pip install -q --disable-pip-version-check "$spec"
    fi
    if ! shapely_ok; then
        .venv/bin/python scripts/shapely_requirement.py check "$qgis_geos" >&2 || true
        echo "No shapely wheel bundles GEOS $qgis_geos: see README, \"Shapely and GEOS\"." >&2
        exit 1
    fi
fi
