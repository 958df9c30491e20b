# stereonav — set-up and entry points. Every target installs into .venv first.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
# One stamp per extra installed: .installed-sim (the simulator), .installed-test (sim, pi, ray
# and the test tools).
STAMP := $(VENV)/.installed
export MUJOCO_GL ?= egl
export PYOPENGL_PLATFORM ?= egl

.PHONY: install run test bench lint clean

install: $(STAMP)-test

$(STAMP)-%: pyproject.toml constraints.txt
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -c constraints.txt -e '.[$*]'
	touch $@

run: $(STAMP)-sim
	$(BIN)/stereonav run

# Two pytest workers (pytest-xdist), one per core of the 2-core machines CI runs on.
test: $(STAMP)-test
	$(BIN)/ruff check .
	$(BIN)/python -m pytest -q -n 2

bench: $(STAMP)-test
	$(BIN)/python -m pytest -q -s tests/benchmarks -p no:cacheprovider -o addopts=""

lint: $(STAMP)-test
	$(BIN)/ruff check .

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis
