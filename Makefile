# Two commands do all the set-up on a fresh machine (Python 3.10+ and pip):
#   make demo   runs the main job (the UR10 pressing the aluminium plate,
#               results and replay.html in out/ur10_aluminium_plate)
#   make test   runs the test suite
# Also: make paper (the paper's two simulations), make benchmark, make compare
# (the estimator comparison, docs/estimator_comparison.md; about 45 min).
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

export DRAKE_ALLOW_NETWORK := meshcat
export MPLBACKEND := Agg

.PHONY: demo paper test benchmark compare clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[test]'
	touch $(STAMP)

demo: $(STAMP)
	$(PY) scripts/simulate.py ur10_aluminium_plate --out out/ur10_aluminium_plate

paper: $(STAMP)
	$(PY) scripts/simulate.py paper_sim1 --out out/paper_sim1
	$(PY) scripts/simulate.py paper_sim2 --out out/paper_sim2

test: $(STAMP)
	$(PY) -m pytest -q

benchmark: $(STAMP)
	$(PY) scripts/benchmark.py

compare: $(STAMP)
	$(PY) scripts/compare_estimators.py --seeds 20 --workers 2

clean:
	rm -rf $(VENV) out
