"""Campaigns: many runs of the diagrams, recorded and summarized.

runner.py is the machinery they share (local processes or Dask, atomic
per-trial records, resume, the manifest, summaries and reports);
point_mass.py and ur10_faults.py are the Monte Carlo campaigns, each with
its base scenario's overrides in the YAML file of its name; comparison.py
runs the estimators side by side, with the settings tuning.py chooses on
environments apart from its scenarios (stored in peer_tuning.yaml);
provenance.py says which commit made a generated page. studies/ holds one
module per docs page's study, each a function its script and the tests
call. Scripts use this package; it uses
diagrams/ and systems/, never scripts/.
"""
