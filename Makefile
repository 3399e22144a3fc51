# Two commands do all the set-up on a fresh machine (Python 3.10+ and pip):
#   make demo   runs the main job (paper simulation 1, results in out/paper_sim1)
#   make test   runs the test suite
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

export DRAKE_ALLOW_NETWORK := meshcat
export MPLBACKEND := Agg

.PHONY: demo test benchmark clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[test]'
	touch $(STAMP)

demo: $(STAMP)
	$(PY) scripts/simulate.py paper_sim1 --out out/paper_sim1

test: $(STAMP)
	$(PY) -m pytest -q

benchmark: $(STAMP)
	$(PY) scripts/benchmark.py

clean:
	rm -rf $(VENV) out
