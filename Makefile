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

.PHONY: setup demo test test-unit test-qgis test-cli lint package translations clean bench bench-quick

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

test-unit: setup
	$(PYTEST) -p no:qgis tests/unit

test-qgis: translations
	$(PYTEST) tests/qgis

test-cli: translations
	$(PYTEST) -p no:qgis tests/cli

lint: setup
	$(PY) -m ruff check .

package: translations
	$(PY) scripts/package.py dist/uavcoverage-$(VERSION).zip

bench: setup
	$(PY) bench/run.py

bench-quick: setup
	$(PY) bench/run.py --quick

clean:
	rm -rf .build dist demo-output .pytest_cache .qgis-settings .hypothesis i18n/*.qm
	find . -name __pycache__ -type d -prune -exec rm -rf {} +
