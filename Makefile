# Two commands do all the set-up on a fresh machine (Python 3.10+ with pip, venv and its headers,
# gcc and g++):
#   make demo   runs the main job (the UR10 pressing the aluminium plate with
#               the estimate-scheduled force gains, results and replay.html
#               in out/ur10_aluminium_plate_scheduled)
#   make test   runs the test suite
# Also: make paper (the paper's two simulations), make tune (the estimators'
# settings for the comparison, campaigns/peer_tuning.yaml), make docs (every results
# page in docs/ but the comparison and the campaigns; about 20 min on 2
# cores, each page states its own time), make benchmark, make compare
# (the estimator comparison, docs/estimator_comparison.md, and the k error
# against time on sim 2; about two and a half hours on 2 cores),
# make campaigns (the Monte Carlo campaigns' results pages in docs/; about
# 7 min on 2 cores).
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

export DRAKE_ALLOW_NETWORK := meshcat
export MPLBACKEND := Agg

.PHONY: demo paper docs test benchmark tune compare campaigns clean

# The compiled systems (setup.py) link the installed drake wheel: drake (the
# version pyproject.toml pins) goes in first, then a build that sees it.
$(STAMP): pyproject.toml setup.py $(wildcard systems/_native/*.c systems/_native/*.cc systems/_native/*.h)
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip setuptools
	$(PY) -m pip install --quiet "$$(sed -n 's/^ *"\(drake==[^"]*\)",*$$/\1/p' pyproject.toml)"
	$(PY) -m pip install --quiet --no-build-isolation -e '.[test]'
	touch $(STAMP)

demo: $(STAMP)
	$(PY) scripts/simulate.py ur10_aluminium_plate_scheduled --out out/ur10_aluminium_plate_scheduled

# Simulation 1 with the paper's fixed gains overshoots (verdict overshoot,
# exit 4: README, "Scenarios"); that exit is its expected one here.
paper: $(STAMP)
	$(PY) scripts/simulate.py paper_sim1 --out out/paper_sim1 || [ $$? -eq 4 ]
	$(PY) scripts/simulate.py paper_sim2 --out out/paper_sim2

docs: $(STAMP)
	$(PY) scripts/scenario_schema.py
	$(PY) scripts/paper_table.py --figures docs/figures --doc docs/paper_simulations.md
	$(PY) scripts/experiments_table.py --figures docs/figures --doc docs/experiments.md
	$(PY) scripts/stiffness_range.py --out out/stiffness_range --doc docs/stiffness_range.md
	cp out/stiffness_range/stiffness_range.png docs/figures/ur10_stiffness_range.png
	cp out/stiffness_range/force_range.png docs/figures/ur10_force_range.png
	$(PY) scripts/gain_schedule_study.py
	$(PY) scripts/balloon_study.py --figures docs/figures --doc docs/balloon.md
	$(PY) scripts/tilted_plane_study.py --figures docs/figures --doc docs/tilted_plane.md
	$(PY) scripts/stiffness_map.py --out out/stiffness_map --figures docs/figures --doc docs/stiffness_map.md
	$(PY) scripts/benchmark.py --doc docs/speed.md

test: $(STAMP)
	$(PY) -m pytest -q

benchmark: $(STAMP)
	$(PY) scripts/benchmark.py

# The estimators' settings, chosen on tuning environments apart from the
# comparison's scenarios (campaigns/peer_tuning.yaml; about ten minutes on one core).
tune: $(STAMP)
	$(PY) scripts/tune_peers.py

compare: $(STAMP)
	$(PY) scripts/compare_estimators.py --seeds 20 --workers 2
	$(PY) scripts/estimator_convergence.py --scenario paper_sim2 --seeds 5 --workers 2

campaigns: $(STAMP)
	$(PY) scripts/sweep.py --trials 500 --seed 1 --out out/campaign_point_mass \
		--no-progress --doc docs/campaign_point_mass.md
	$(PY) scripts/sweep.py --campaign ur10_faults --trials 100 --seed 1 \
		--out out/campaign_ur10_faults --no-progress --doc docs/campaign_ur10_faults.md

clean:
	rm -rf $(VENV) out
