"""docs/tutorial.ipynb executed as a reader runs it: every cell, in order, in
a fresh kernel of this interpreter (ipykernel's own `python3`, whatever
kernels are installed elsewhere), with the network closed to all but
Meshcat and matplotlib drawing off screen. A cell that raises fails the
test; so does a last cell whose checks did not run, and numbers that are not
scenario paper_sim1's."""

import os
import sys
from pathlib import Path

import nbformat
from jupyter_client.kernelspec import KernelSpecManager
from jupyter_client.manager import KernelManager
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOK = ROOT / "docs" / "tutorial.ipynb"
# What the notebook's last cell prints once its assertions have passed.
CHECKS_PASSED = "checks passed: k, b and p_e within 1 % of the truth"
# Run after the notebook's cells, in its kernel: its numbers are paper_sim1's.
SAME_AS_PAPER_SIM1 = """
from diagrams.scenario import load_scenario

s = load_scenario("paper_sim1")
expected = {
    "k_e": s.environment.stiffness, "b_e": s.environment.damping,
    "p_e": s.environment.surface_position, "mass": s.station.mass,
    "initial_position": s.station.initial_position,
    "initial_velocity": s.station.initial_velocity, "time_step": s.station.time_step,
    "beta": s.sensor.threshold, "z0": s.estimator.z0, "delta1": s.estimator.delta1,
    "delta2": s.estimator.delta2, "epsilon": s.estimator.epsilon,
    "kp1": s.controller.kp1, "kd": s.controller.kd, "kp2": s.controller.kp2,
    "bf": s.controller.bf, "lam": s.controller.virtual_damping_gain,
    "bv_max": s.controller.max_virtual_damping, "F_d": s.controller.desired_force,
    "p_d_coefficients": s.task.approach.polynomial, "duration": s.simulation_duration,
}
differ = {name: (globals()[name], value) for name, value in expected.items()
          if globals()[name] != value}
assert not differ, differ
# What the notebook leaves at its defaults or states in its systems' arguments.
assert s.station.viscous_friction == [0.0] * 3 and s.sensor.period == s.station.time_step
assert s.sensor.noise_std == [0.0] * 3 and s.sensor.lowpass_cutoff_hz == 0.0
assert (type(s.estimator).__name__, s.estimator.period) == (
    "BfgsCumulative", s.station.time_step)
assert (s.controller.period, s.controller.mass, s.controller.gain_schedule,
        s.controller.contact_switch, s.controller.guarded_approach) == (
    0.0, mass, "paper", "flag", False)
print("same as paper_sim1")
"""


def outputs_text(cell):
    return "".join(out.get("text", "") for out in cell.get("outputs", [])
                   if out.get("output_type") == "stream")


def test_tutorial_notebook_runs_and_checks_the_estimates():
    nb = nbformat.read(NOTEBOOK, as_version=4)
    assert all(not cell.get("outputs") and cell.get("execution_count") is None
               for cell in nb.cells if cell.cell_type == "code"), \
        "docs/tutorial.ipynb is committed with its outputs: strip them"
    nb.cells.append(nbformat.v4.new_code_cell(SAME_AS_PAPER_SIM1))
    nb.cells.append(nbformat.v4.new_code_cell("import sys\nprint(sys.executable)"))
    # The native kernel only: ipykernel's spec, run by this interpreter.
    km = KernelManager(kernel_name="python3",
                       kernel_spec_manager=KernelSpecManager(kernel_dirs=[]))
    env = dict(os.environ, DRAKE_ALLOW_NETWORK="meshcat", MPLBACKEND="Agg",
               PYTHONPATH=os.pathsep.join(
                   [str(ROOT)] + [p for p in [os.environ.get("PYTHONPATH")] if p]))
    client = NotebookClient(nb, km=km, timeout=600,
                            resources={"metadata": {"path": str(ROOT / "docs")}})
    client.execute(env=env)  # raises CellExecutionError on the first failing cell
    code = [cell for cell in nb.cells if cell.cell_type == "code"]
    assert CHECKS_PASSED in outputs_text(code[-3])
    assert "same as paper_sim1" in outputs_text(code[-2])
    assert outputs_text(code[-1]).strip() == sys.executable
