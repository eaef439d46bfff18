# hhtsim: `make demo` and `make test` set up everything they need on a fresh Debian machine.
SHELL := /bin/bash
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
# Headless OpenGL: EGL (Mesa) by default, OSMesa as the fallback (hhtsim picks at import time).
DEB_PACKAGES := libegl1 libgl1 libegl-mesa0 libosmesa6
# Headless Chromium + ChromeDriver: the batch report's browser test (skipped, with the reason,
# where they are missing and cannot be installed).
TEST_DEB_PACKAGES := chromium chromium-driver
OUT    ?= demo_out

.PHONY: demo test docs bench system system-test venv clean

# $(1): Debian packages; $(2): "required" (stop when they cannot be installed) or "optional".
define deb_install
	@missing=""; for p in $(1); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
	    echo "installing Debian packages:$$missing"; \
	    (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing >/dev/null) \
	      || { echo "apt-get failed; install these Debian packages:$$missing"; [ "$(2)" = optional ]; }; \
	  elif [ "$(2)" = optional ]; then echo "note: without$$missing the tests that need them are skipped"; \
	  else echo "please install these Debian packages (as root: apt-get install$$missing)"; exit 1; fi; \
	fi
endef

system:
	$(call deb_install,$(DEB_PACKAGES),required)

system-test: system
	$(call deb_install,$(TEST_DEB_PACKAGES),optional)

$(STAMP): pyproject.toml
	@$(PYTHON) -c 'import sys; sys.exit(sys.version_info < (3, 11))' \
	  || { echo "hhtsim needs Python >= 3.11; set PYTHON=/path/to/python3.11"; exit 1; }
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	@$(PY) -m pip install -q --upgrade pip
	@$(PY) -m pip install -q -e '.[test]'
	@$(PY) -m pip check
	@touch $(STAMP)

venv: system $(STAMP)

demo: venv
	$(VENV)/bin/hhtsim demo -o $(OUT)

# two processes, a test file each (1807 tests: 10.4 min in one, 7.6 in two on this 2-core machine)
test: system-test $(STAMP)
	$(PY) -m pytest -q -n 2 --dist loadfile

# The documentation site: API from the docstrings, CLI from the parser, the example gallery run
# on built-in data; warnings are errors. Output: docs/_build/html/index.html
DOCS_STAMP := $(VENV)/.docs-installed
$(DOCS_STAMP): pyproject.toml $(STAMP)
	@$(PY) -m pip install -q -e '.[docs]'
	@touch $(DOCS_STAMP)

docs: system $(DOCS_STAMP)
	$(PY) -m sphinx -W --keep-going -q -b html docs docs/_build/html
	@echo "docs: docs/_build/html/index.html"

bench: venv
	@for b in benchmarks/bench_*.py; do echo "== $$b"; $(PY) $$b || exit 1; done
	@# the physics gate on clean capture: its limits and false alarms, then its detection power
	@for b in benchmarks/calibrate_physics.py benchmarks/gate_power.py; do echo "== $$b"; $(PY) $$b || exit 1; done

clean:
	rm -rf $(VENV) $(OUT) .pytest_cache docs/_build docs/generated docs/auto_examples
