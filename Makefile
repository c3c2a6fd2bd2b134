# The two set-up commands of the README: `make demo` (the main job) and `make test` (the tests).
# Both work on a fresh machine: they create .venv and install what they need.
#
# TORCH_SPEC picks the torch build. The default pins the CPU wheel this project's machines carry; elsewhere any
# torch >= 2.2 works, e.g. `make test TORCH_SPEC="torch>=2.2"` (ask your package index for a CPU build if you
# have no GPU, or a plain `torch` requirement may pull a multi-GB CUDA build).
PYTHON ?= python3
VENV ?= .venv
TORCH_SPEC ?= torch==2.13.0
PY := $(VENV)/bin/python
PIP := $(PY) -m pip --disable-pip-version-check -q

.PHONY: install test lint docs wheel-check bench demo clean

# The core (editable, with every extra), then the reference pipeline `sard` (examples/pyproject.toml, editable; its
# dependencies are the core's extras installed just before): `python -m sard.train` and `sard-train` work anywhere.
$(VENV)/.installed: pyproject.toml examples/pyproject.toml Makefile
	$(PYTHON) -m venv $(VENV)
	$(PIP) install "$(TORCH_SPEC)"
	$(PIP) install -e ".[dev,torch,docs,mujoco,train,cluster]"
	$(PIP) install --no-deps -e examples
	touch $@

install: $(VENV)/.installed

lint: install
	$(VENV)/bin/ruff check .

test: install lint
	$(PY) -m pytest -q

docs: install
	$(PY) docs/figures.py
	NO_MKDOCS_2_WARNING=1 $(VENV)/bin/mkdocs build --strict -q
	@if find site -name '*.py' | grep -q .; then echo 'scripts were published with the site:'; find site -name '*.py'; exit 1; fi

# Build the wheel, install it into a fresh venv WITHOUT torch or mujoco, import the core and the adapters, and check
# that the reference pipeline (sard, installed from examples/pyproject.toml) is not in it.
wheel-check: install
	rm -rf dist build
	$(PY) -m build --wheel -q -o dist .
	$(PYTHON) -m venv build/wheel-venv
	build/wheel-venv/bin/python -m pip --disable-pip-version-check -q install dist/symdesign-*.whl
	cd build && wheel-venv/bin/python -c "import symdesign, symdesign.adapters, symdesign.adapters.nge, symdesign.testing, sys; \
		assert 'torch' not in sys.modules and 'mujoco' not in sys.modules; \
		import importlib.util; assert importlib.util.find_spec('sard') is None, 'sard is in the core wheel'; \
		print('wheel ok:', symdesign.__version__, symdesign.__file__)"

bench: install
	$(PY) benchmarks/bench_lattice.py
	$(PY) benchmarks/bench_maps.py
	$(PY) benchmarks/bench_distributions.py
	$(PY) benchmarks/bench_nge.py

demo: install
	$(PY) -m sard.demo

clean:
	rm -rf $(VENV) build dist site
