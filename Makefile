# xacrokit: `make demo` expands the bundled Gurdy robot, `make test` runs every test.
PYTHON ?= python3
VENV := .venv
REF := .venv-ref
BIN := $(VENV)/bin
EXAMPLE := examples/gurdy/robot/gurdy.urdf.xacro

.PHONY: demo test venv test-deps reference clean

demo: $(VENV)/.installed
	@mkdir -p build
	$(BIN)/xacro $(EXAMPLE) -o build/gurdy.urdf
	@$(BIN)/python -c "import xml.etree.ElementTree as E; r = E.parse('build/gurdy.urdf').getroot(); \
	print('build/gurdy.urdf: robot', repr(r.get('name')), '-', len(r.findall('link')), 'links,', len(r.findall('joint')), 'joints')"

venv: $(VENV)/.installed

$(VENV)/.installed: pyproject.toml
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

test: test-deps reference
	$(BIN)/python -m pytest

clean:
	rm -rf build .cache .pytest_cache
