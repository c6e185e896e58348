#!/usr/bin/env python3
"""What planning from Python costs over planning in C++ (the binding's overhead).

    OPENBLAS_NUM_THREADS=1 PYTHONPATH=build/python python3 benchmarks/python/bench_python_overhead.py \\
        [--bin=build/bin] [--repeats=20]

On scripts/plan_example's inputs and flags (generated here): (1) whole processes, oasis_plan against
examples/python/plan_from_g2o.py with the same flags, median wall time of --repeats runs each,
interleaved; (2) in one process, the wall time of ActiveSlamPlugin.plan() called from Python
against the C++ planner's own clock of the same call (PlannerStats.setup_seconds +
total_seconds), and of CovarianceRecovery.marginal(). Prints the figures and their ratios."""

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

import oasis

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, "..", "..", "examples", "python", "plan_from_g2o.py")
SCRIPTS = os.path.join(HERE, "..", "..", "scripts")
# The flags scripts/plan_example gives oasis_plan.
PLAN_FLAGS = ["--optimize", "--iterations=15", "--budget_ms=0", "--max_revisit_distance=12", "--seed=1"]


def inputs(directory, bin_dir):
    """scripts/plan_example's inputs (and its run of oasis_plan) in `directory`."""
    subprocess.run([os.path.join(SCRIPTS, "plan_example")], check=True, capture_output=True,
                   env=dict(os.environ, OASIS_BIN=bin_dir, OASIS_OUT=directory))
    return tuple(os.path.join(directory, name) for name in ("survey.g2o", "saliency.csv", "lookahead.csv"))


def wall(command):
    start = time.perf_counter()
    subprocess.run(command, check=True, capture_output=True)
    return time.perf_counter() - start


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--bin", default=os.path.join(HERE, "..", "..", "build", "bin"))
    parser.add_argument("--repeats", type=int, default=20)
    args = parser.parse_args(argv)
    directory = tempfile.mkdtemp(prefix="bench_python_overhead_")
    graph, saliency, lookahead = inputs(directory, args.bin)
    flags = [f"--graph={graph}", f"--saliency={saliency}", f"--lookahead={lookahead}", *PLAN_FLAGS]

    cpp, python = [], []
    for k in range(args.repeats):
        cpp.append(wall([os.path.join(args.bin, "oasis_plan"), *flags]))
        python.append(wall([sys.executable, EXAMPLE, *flags]))
        print(f"  process pair {k + 1}/{args.repeats}", file=sys.stderr, end="\r")
    print(file=sys.stderr)
    c, p = statistics.median(cpp), statistics.median(python)
    print(f"whole process, median of {args.repeats}: oasis_plan {c * 1e3:.1f} ms, plan_from_g2o.py {p * 1e3:.1f} ms "
          f"(x{p / c:.2f}, +{(p - c) * 1e3:.1f} ms; Python's start and `import oasis` included)")

    start = time.perf_counter()
    subprocess.run([sys.executable, "-c", "import oasis"], check=True)
    print(f"python3 -c 'import oasis': {(time.perf_counter() - start) * 1e3:.1f} ms")

    g = oasis.read_g2o(graph)
    g.optimize()
    for node, value in oasis.read_saliency_csv(saliency, g.node_ids):
        g.set_metadata(node, oasis.NodeMetadata(local_saliency=value))
    snapshot = g.take_snapshot()
    current = g.node_ids[-1]
    poses = oasis.read_lookahead_csv(lookahead, g.estimate(current))
    registry = oasis.PluginRegistry()
    registry.register_builtin_plugins()
    host = oasis.PluginHost()
    host.add(registry, "active_slam", {"iterations": 15, "budget_ms": 0, "depth_sigma": 0,
                                       "attitude_sigma": 0, "max_revisit_distance": 12,
                                       "uncertainty_threshold": 1e-3})
    host.start_all()
    host.dispatch(snapshot)
    plugin = host.active_slam()
    outside, inside = [], []
    for _ in range(args.repeats):
        start = time.perf_counter()
        result = plugin.plan(current, poses)
        outside.append(time.perf_counter() - start)
        inside.append(result.stats.setup_seconds + result.stats.total_seconds)
    o, i = statistics.median(outside), statistics.median(inside)
    print(f"ActiveSlamPlugin.plan, median of {args.repeats}: from Python {o * 1e3:.3f} ms, the planner's own clock "
          f"{i * 1e3:.3f} ms (x{o / i:.3f}, +{(o - i) * 1e6:.0f} us: problem assembly and result "
          f"conversion)")
    covariance = oasis.CovarianceRecovery(snapshot)
    count = 2000
    start = time.perf_counter()
    for _ in range(count):
        covariance.marginal(current)
    print(f"CovarianceRecovery.marginal: {(time.perf_counter() - start) / count * 1e6:.1f} us per call from Python")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
