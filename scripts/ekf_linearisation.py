#!/usr/bin/env python3
"""Why the EKF on [k, b, p_e] stops short on the paper's noise-free
simulations (docs/design.md, "The EKF's linearisation"): its first updates on
each axis of its own closed loop, with the linearisation's remainder and the
covariance, the settled press's constraint it ends on, the filter without
process noise against the least-squares solution of its own linearised rows,
and the final errors of other settings (campaigns/studies/ekf_linearisation.py).

  python scripts/ekf_linearisation.py [--scenarios paper_sim1 paper_sim2] [--rows 6]

Prints Markdown tables; about two minutes.
"""

import argparse
import os
import sys

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")

from campaigns.studies.ekf_linearisation import ekf_trace, settings_table  # noqa: E402

SCENARIOS = ("paper_sim1", "paper_sim2")
AXES = "xyz"


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, like every other input error here
        self.exit(2, f"error: {message}\n")


def _trace_tables(trace, rows):
    print(f"\n{trace['scenario']}: k0 = {trace['k0']:g} N/m, beta = {trace['beta']:g} N "
          f"(the replay ends where the loop does: {trace['matches_loop']})\n")
    print("| axis | t [ms] | F [N] | p - p_e [mm] | k before [N/m] | p_e before - p_e [mm] | "
          "remainder [N] | k after [N/m] | p_e after - p_e [mm] | std k [N/m] | "
          "std p_e [mm] |")
    print("|---|" + "---|" * 10)
    for i, axis in trace["axes"].items():
        pe = axis["truth"]["p_e"]
        for r in axis["rows"][1:rows + 1]:
            print(f"| {AXES[i]} | {1e3 * r['t']:.0f} | {r['force']:.2f} | "
                  f"{1e3 * r['depth']:.3f} | {r['k_before']:.0f} | "
                  f"{1e3 * (r['p_e_before'] - pe):.2f} | {r['remainder']:.1f} | "
                  f"{r['k']:.0f} | {1e3 * (r['p_e'] - pe):.2f} | {r['k_std']:.3g} | "
                  f"{1e3 * r['p_e_std']:.3g} |")
    print("\n| axis | true k [N/m] | start p_e - p_e [mm] | updates that moved it | last "
          "[ms] | RMS remainder [N] | RMS F [N] | k error [%] | p_e error [mm] | NEES | "
          "k (p_ss - p_e) [N] | F_d [N] |")
    print("|---|" + "---|" * 11)
    for i, a in trace["axes"].items():
        e = a["errors"]
        last = "-" if a["last_update_s"] is None else f"{1e3 * a['last_update_s']:.0f}"
        print(f"| {AXES[i]} | {a['truth']['k']:g} | {1e3 * a['first_p_e_error']:.2f} | "
              f"{a['updates']} | {last} | {a['rms_remainder']:.3g} | {a['rms_force']:.3g} | "
              f"{100 * e['k_relative']:.1f} | {1e3 * e['p_e_m']:.2f} | {a['nees']:.3g} | "
              f"{a['settled_product']:.4f} | {a['desired_force']:g} |")


def _identity(name):
    """The filter without process noise against the least-squares solution
    of its own rows."""
    trace = ekf_trace(name, {"process_noise": [0.0, 0.0, 0.0]})
    worst = 0.0
    for a in trace["axes"].values():
        last = a["rows"][-1]
        x, rows = [last["k"], last["b"], last["p_e"]], a["rows_solution"]
        worst = max(worst, max(abs(p - q) / abs(q) for p, q in zip(x, rows)))
    print(f"\n{name}, process_noise 0: the filter's final (k, b, p_e) against the "
          f"least-squares solution of its linearised rows: largest relative difference "
          f"{worst:.2g}")


def main(argv=None):
    parser = _Parser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", nargs="+", default=list(SCENARIOS))
    parser.add_argument("--rows", type=int, default=6, help="updates shown per axis")
    args = parser.parse_args(argv)
    for name in args.scenarios:
        if name not in SCENARIOS:
            parser.error(f"--scenarios: unknown value '{name}' "
                         f"(allowed: {', '.join(SCENARIOS)})")
    if not 0 <= args.rows <= 1000:
        parser.error(f"--rows: must be an integer in [0, 1000] (got {args.rows})")
    for name in args.scenarios:
        _trace_tables(ekf_trace(name), args.rows)
    _identity(args.scenarios[0])
    print("\n| scenario | setting | k error [%] (x, y, z) | b error [%] | p_e error [mm] |")
    print("|---|---|---|---|---|")
    for row in settings_table(args.scenarios):
        e = row["errors"]
        cells = [", ".join(f"{s * v:.3g}" for v in e[key]) for key, s in
                 (("k_relative", 100), ("b_relative", 100), ("p_e_m", 1e3))]
        print(f"| `{row['scenario']}` | {row['setting']} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
