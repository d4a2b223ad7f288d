# xacrokit: `make demo` expands the bundled Gurdy robot, `make test` runs every test.
PYTHON ?= python3
VENV := .venv
REF := .venv-ref
BIN := $(VENV)/bin
EXAMPLE := examples/gurdy/robot/gurdy.urdf.xacro

.PHONY: demo test venv test-deps reference view-assets maybe-view-assets bench fuzz clean

demo: $(VENV)/.installed
	@mkdir -p build
	$(BIN)/xacro $(EXAMPLE) -o build/gurdy.urdf
	@$(BIN)/python -c "import xml.etree.ElementTree as E; r = E.parse('build/gurdy.urdf').getroot(); \
	print('build/gurdy.urdf: robot', repr(r.get('name')), '-', len(r.findall('link')), 'links,', len(r.findall('joint')), 'joints')"

venv: $(VENV)/.installed

# the bin/ scripts are copied into the venv when installed: a change to them reinstalls
$(VENV)/.installed: pyproject.toml bin/xacro bin/xacrokit
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --disable-pip-version-check -e .
	@touch $@

test-deps: $(VENV)/.test-installed

$(VENV)/.test-installed: $(VENV)/.installed
	$(BIN)/pip install --quiet --disable-pip-version-check -e '.[test]'
	@touch $@

# The reference ros/xacro 2.1.1, isolated in its own venv: only ever run as a subprocess (the oracle).
reference: $(REF)/.installed

$(REF)/.installed:
	$(PYTHON) -m venv $(REF)
	$(REF)/bin/pip install --quiet --disable-pip-version-check xacro==2.1.1 ros-ament-index-python pyyaml
	@touch $@

# The 3D viewer's bundle (three.js, urdf-loader; built from web/ with npm, never committed).
# `make test` builds it when npm is available; the browser tests skip without it.
VIEW_BUNDLE := src/xacrokit/viewer_assets/viewer.js

view-assets: $(VIEW_BUNDLE)

$(VIEW_BUNDLE): web/package.json web/package-lock.json $(wildcard web/src/*) web/build.mjs
	cd web && npm ci --no-audit --no-fund && npm run build

maybe-view-assets:
	@if command -v npm >/dev/null 2>&1; then $(MAKE) --no-print-directory view-assets; \
	else echo "npm not found: the viewer bundle is not built, its browser tests will skip"; fi

test: test-deps reference maybe-view-assets
	$(BIN)/python -m pytest

# Benchmarks against the reference (not part of `make test`; needs the reference venv).
bench: test-deps reference
	$(BIN)/pip install --quiet --disable-pip-version-check lxml
	$(BIN)/python -m compileall -q src
	$(BIN)/python bench/run.py

# A longer fuzzing run than the bounded one in `make test` (robustness, and the generated
# documents compared with the reference).
fuzz: test-deps
	XACROKIT_FUZZ=long $(BIN)/python -m pytest -q tests/fuzz tests/differential/test_generated.py

clean:
	rm -rf build .cache .pytest_cache
