# UAV Coverage Planner: `make demo` and `make test` do all the set-up on a fresh Debian 12 machine.
SHELL := /bin/bash
PY := .venv/bin/python
export QT_QPA_PLATFORM := offscreen
export XDG_RUNTIME_DIR := $(CURDIR)/.build/xdg
PYTEST := $(PY) -m pytest -p no:cacheprovider
# pytest exits 5 when a layer collects no tests: not a failure, and the next layers still run.
NO_TESTS_OK := || test $$? -eq 5
LRELEASE := $(firstword $(wildcard /usr/lib/qt5/bin/lrelease /usr/lib/qt6/bin/lrelease) lrelease)
VERSION := $(shell sed -n 's/^version=//p' metadata.txt)

.PHONY: setup demo test test-unit test-qgis test-cli test-matrix lint package translations changelog clean \
	bench bench-setup bench-quick

setup:
	@scripts/setup.sh
	@mkdir -p .build/xdg && chmod 700 .build/xdg

translations: setup
	$(PY) scripts/update_ts.py i18n/uavcoverage_pt_BR.ts
	$(LRELEASE) -silent i18n/uavcoverage_pt_BR.ts -qm i18n/uavcoverage_pt_BR.qm

demo: translations
	$(PY) scripts/demo.py

test: translations
	$(PYTEST) -p no:qgis tests/unit $(NO_TESTS_OK)
	$(PYTEST) tests/qgis $(NO_TESTS_OK)
	$(PYTEST) -p no:qgis tests/cli $(NO_TESTS_OK)

# `make test` again inside Debian 13 (QGIS 3.40) and sid (QGIS 3.44) chroots, built once with debootstrap
# under /var/cache/uavcoverage (UAVCOVERAGE_CHROOTS); as root. SUITES="trixie" runs one.
test-matrix:
	scripts/test_matrix.sh $(SUITES)

test-unit: setup
	$(PYTEST) -p no:qgis tests/unit

test-qgis: translations
	$(PYTEST) tests/qgis

test-cli: translations
	$(PYTEST) -p no:qgis tests/cli

# ruff (whole repository) and mypy (plugin/core) read pyproject.toml. vermin reads no pyproject: the minimum
# Python (3.9, QGIS 3.22 on Windows) is its -t here and in .pre-commit-config.yaml, beside ruff's
# target-version and mypy's python_version. Annotations are never evaluated at run time (postponed by
# `from __future__ import annotations`, no get_type_hints), hence --no-eval-annotations. Every tool runs
# even when an earlier one fails; the target fails if any did.
VERMIN_FLAGS := -t=3.9- --violations --no-tips --no-eval-annotations --no-make-paths-absolute -q -vvv
# bandit is the security scan plugins.qgis.org runs on every upload (a finding can block the version), over
# every Python file the zip ships, all its tests. A finding accepted on purpose carries `# nosec Bxxx` on its
# line with the reason; no test is skipped wholesale.

lint: setup
	@status=0; \
	echo "== ruff"; .venv/bin/ruff check --output-format concise . || status=1; \
	echo "== mypy"; .venv/bin/mypy || status=1; \
	echo "== vermin (Python 3.9)"; .venv/bin/vermin $(VERMIN_FLAGS) plugin __init__.py || status=1; \
	echo "== bandit"; .venv/bin/bandit -q -r plugin __init__.py || status=1; \
	exit $$status

# metadata.txt's changelog= (what the QGIS plugin repository shows) from CHANGELOG.md; standard library only.
changelog:
	python3 scripts/changelog.py

package: translations
	$(PY) scripts/package.py dist/uavcoverage-$(VERSION).zip

# OR-Tools, the bench's baseline, is a bench-only dependency (bench/requirements.txt), installed on demand.
bench-setup: setup
	@$(PY) -c "import ortools" 2>/dev/null || $(PY) -m pip install -q --disable-pip-version-check \
		-r bench/requirements.txt $$($(PY) -c "import numpy; print('numpy<2' if numpy.__version__ < '2' else '')")

bench: bench-setup
	$(PY) bench/run.py

bench-quick: bench-setup
	$(PY) bench/run.py --quick --time-limit 8

# Issue 17: several sorties per UAV against one UAV resuming its mission and equal strips (no OR-Tools needed).
.PHONY: bench-sorties
bench-sorties: setup
	$(PY) bench/sorties.py

clean:
	rm -rf .build dist demo-output .pytest_cache .qgis-settings .hypothesis i18n/*.qm
	find . -name __pycache__ -type d -prune -exec rm -rf {} +
