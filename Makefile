# The two commands a new user runs first: `make demo` and `make test`.
# Both create .venv on a fresh machine and install everything they need into it.
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed-stamp
# The 32-bit MicroPython (WebAssembly port, npm) that tests/firmware/test_mp32.py runs under node.
NODE_STAMP := node_modules/.installed-stamp

.PHONY: demo test lint bench clean vectors

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -e '.[test]'
	touch $(STAMP)

$(NODE_STAMP): package.json package-lock.json
	npm ci --no-audit --no-fund
	touch $(NODE_STAMP)

demo: $(STAMP)
	$(VENV)/bin/magloc demo

lint: $(STAMP)
	$(VENV)/bin/ruff check .
	$(VENV)/bin/ruff format --check .

test: $(STAMP) $(NODE_STAMP) lint
	$(PY) -m pytest -q

bench: $(STAMP) $(NODE_STAMP)
	for b in benchmarks/*.py; do echo "== $$b"; $(PY) $$b || exit 1; done

vectors: $(STAMP)
	$(PY) protocol/vectors/generate.py

clean:
	rm -rf $(VENV) node_modules .pytest_cache .hypothesis build host/src/*.egg-info
