# SPDX-License-Identifier: GPL-2.0-only
#
#   make venv     create/refresh .venv: pinned deps + editable install (rebuilds the C++ plugin)
#   make plugin   fast C++ rebuild straight into .venv (after one `make venv`)
#   make demo     venv, then run the quick icebreaking case and write its report
#   make inputs   re-render the committed example decks inputs/<case>/ and inputs/toml/*.toml
#   make test     venv, then pytest
#   make clean    remove .venv, build/ and caches
#
# Only needs python3.11 and a C++17 compiler; cmake/ninja come from PyPI into the venv.

PYTHON      ?= python3.11
VENV        ?= .venv
BIN         := $(VENV)/bin
VPY         := $(BIN)/python
# Dependencies are (re)installed when pyproject.toml changes (the stamp); the editable
# install itself runs on every `make venv`: it is an incremental CMake/ninja build, ~2 s when
# nothing changed, and it never misses a changed, added or removed source file.
DEPS_STAMP  := $(VENV)/.icecspm-deps
BUILD_DEPS  := 'scikit-build-core>=0.11' 'cmake>=3.20' ninja
PIP         := $(VPY) -m pip
PIP_FLAGS   ?= --disable-pip-version-check
# the persistent scikit-build-core build dir (pyproject: build-dir = "build/{wheel_tag}")
BUILD_DIR   ?= build/py3-none-linux_$(shell uname -m)
TEST_TIMEOUT ?= 3600
PYTEST_ARGS ?=

.PHONY: venv plugin demo inputs test clean help

help:
	@sed -n 's/^#   //p' Makefile

$(VPY):
	$(PYTHON) -m venv $(VENV)

$(DEPS_STAMP): pyproject.toml | $(VPY)
	$(PIP) install $(PIP_FLAGS) $(BUILD_DEPS)
	# runtime + test deps of icecspm (also the build deps: lammps[mpi] ships the headers/mpi.h)
	$(VPY) -c "import tomllib; p = tomllib.load(open('pyproject.toml', 'rb'))['project']; \
	  print('\n'.join(p['dependencies'] + p['optional-dependencies']['test']))" > $(VENV)/.icecspm-reqs.txt
	$(PIP) install $(PIP_FLAGS) -r $(VENV)/.icecspm-reqs.txt
	touch $@

venv: $(DEPS_STAMP)
	$(PIP) install $(PIP_FLAGS) --no-build-isolation --no-deps -e '.[test]'

# Fast inner loop for C++ work: rebuild the .so and install it (and _build_info.py) where the
# editable install looks for it.  New/removed .cpp files are picked up (CONFIGURE_DEPENDS).
# The .so is staged and then renamed into place: overwriting it in place would crash LAMMPS
# runs that have it mapped (a running test or simulation).
plugin:
	@test -f $(BUILD_DIR)/CMakeCache.txt || { echo "run 'make venv' once first"; exit 1; }
	$(BIN)/cmake --build $(BUILD_DIR)
	rm -rf $(BUILD_DIR)/stage
	$(BIN)/cmake --install $(BUILD_DIR) --prefix $(BUILD_DIR)/stage
	platlib=$$($(VPY) -c 'import sysconfig; print(sysconfig.get_path("platlib"))'); \
	  for f in $$(cd $(BUILD_DIR)/stage && find . -type f); do \
	    mkdir -p "$$platlib/$$(dirname $$f)"; \
	    cp "$(BUILD_DIR)/stage/$$f" "$$platlib/$$f.new" && mv -f "$$platlib/$$f.new" "$$platlib/$$f"; \
	  done

demo: venv
	$(BIN)/icecspm run icebreaking --resolution quick --np 2

# The example inputs are rendered by the package; tests/test_examples.py fails when they are
# stale (after a change of a case's defaults, deck or sources): run this and commit inputs/.
inputs: venv
	$(VPY) -m icecspm.examples inputs

# faulthandler_timeout: a test stuck for 15 min dumps every thread's traceback; `timeout`
# bounds the whole run (CI allows 90 min).
test: venv
	timeout --signal=INT --kill-after=60 $(TEST_TIMEOUT) \
	  $(VPY) -m pytest -q -ra --durations=10 -o faulthandler_timeout=900 tests $(PYTEST_ARGS)

clean:
	rm -rf $(VENV) build _skbuild dist .pytest_cache
	find . -name __pycache__ -type d -not -path './.git/*' -prune -exec rm -rf {} +
