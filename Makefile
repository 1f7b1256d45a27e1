# Set-up and entry points for a fresh machine.  `make demo` and `make test` are all you need.
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.pano4d-installed

.PHONY: setup demo test bench clean

setup: $(STAMP)

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q torch==2.13.0
	$(PY) -m pip install -q -e '.[dev]'
	touch $(STAMP)

demo: setup
	$(VENV)/bin/pano4d demo --out demo_out

test: setup
	$(VENV)/bin/ruff check src tests bench
	$(PY) -m pytest -q

clean:
	rm -rf $(VENV) demo_out .pytest_cache
