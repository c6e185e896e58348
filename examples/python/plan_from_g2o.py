#!/usr/bin/env python3
"""Plans one active-SLAM planning event on a g2o pose graph from Python, as oasis_plan does.

    PYTHONPATH=build/python python3 examples/python/plan_from_g2o.py --graph=F.g2o --saliency=S.csv \\
        --lookahead=L.csv [--current=ID] [--optimize] [--iterations=K] [--budget_ms=N] \\
        [--max_revisit_distance=D] [--seed=K] [--json=OUT.json]

The same inputs, defaults and output as oasis_plan (examples/plan/README.md): the graph's last
vertex is the current keyframe unless --current names one; a g2o graph has no depth or attitude
factors, so the planner's virtual poses get none either; the uncertainty threshold is 1.5 times
the current keyframe's U. Prints the action, U and length, and --json writes oasis_plan's keys.
"""

import argparse
import json
import math
import sys

import numpy as np

import oasis

THRESHOLD_FACTOR = 1.5  # U_upper = 1.5 U(current), oasis_plan's "auto" threshold


def csv_rows(path, fields):
    """The rows of a CSV file (a header line of non-numbers, blank lines and # comments skipped)
    as (line number, fields as floats); ValueError naming the line otherwise."""
    rows = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, start=1):
            items = [item.strip() for item in line.strip().split(",")]
            if not line.strip() or items[0].startswith("#"):
                continue
            try:
                values = [float(item) for item in items]
            except ValueError:
                if not rows and not any(is_number(item) for item in items):
                    continue  # the header
                raise ValueError(f"{path}: line {number}: not numbers: {line.strip()!r}") from None
            if len(values) not in fields:
                raise ValueError(f"{path}: line {number}: {len(values)} fields, expected {' or '.join(map(str, fields))}")
            rows.append((number, values))
    if not rows:
        raise ValueError(f"{path}: no values")
    return rows


def is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def lookahead_poses(path, start):
    """The look-ahead poses; a point without a quaternion takes the current pose's rotation."""
    poses = []
    for _, values in csv_rows(path, (3, 7)):
        rotation = values[3:] if len(values) == 7 else start.rotation
        poses.append(oasis.Pose3(values[:3], np.asarray(rotation) / np.linalg.norm(rotation)))
    return poses


def plan_json(result, current, current_uncertainty, threshold):
    """oasis_plan's JSON."""
    points = lambda poses: [list(map(float, pose.translation)) for pose in poses]  # noqa: E731
    stats = result.stats
    return {
        "action": result.action, "status": result.status, "current_node": current,
        "current_uncertainty": current_uncertainty, "predicted_uncertainty": result.predicted_uncertainty,
        "predicted_length_m": result.predicted_length, "predicted_cost": result.predicted_cost,
        "revisit_distance_m": result.revisit_distance, "explore_uncertainty": result.explore_uncertainty,
        "explore_cost": result.explore_cost, "expected_registrations": result.expected_registrations,
        "threshold": threshold, "path": points(result.path), "revisit_path": points(result.revisit_path),
        "stats": {"candidates_propagated": stats.candidates_propagated,
                  "candidates_processed": stats.candidates_processed, "iterations": stats.iterations,
                  "vertices": stats.vertices, "edges": stats.edges, "total_seconds": stats.total_seconds,
                  "seconds_to_best": stats.seconds_to_best, "iterations_to_best": stats.iterations_to_best},
    }


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--graph", required=True, help="g2o pose graph")
    parser.add_argument("--saliency", required=True, help="CSV of node_id,saliency")
    parser.add_argument("--lookahead", required=True, help="CSV of x,y,z[,qx,qy,qz,qw]")
    parser.add_argument("--current", type=int, help="the current keyframe (default: the last vertex)")
    parser.add_argument("--optimize", action="store_true", help="optimize the graph before planning")
    parser.add_argument("--iterations", type=int, default=0, help="RRG iterations (0: the time budget alone)")
    parser.add_argument("--budget_ms", type=float, default=1000.0, help="time budget per event, ms (0: none)")
    parser.add_argument("--max_revisit_distance", "--d_upper", type=float, default=40.0, help="d_upper, m")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--json", help="write the plan here")
    args = parser.parse_args(argv)

    graph = oasis.read_g2o(args.graph)
    current = args.current if args.current is not None else graph.node_ids[-1]
    if not graph.has_node(current):
        raise KeyError(f"--current: node {current} is not a vertex of {args.graph}")
    if args.optimize:
        summary = graph.optimize()
        if not summary.usable:
            raise RuntimeError(f"--optimize: the solver failed: {summary}")
        print(f"optimized: {summary}")
    for number, (node, saliency) in csv_rows(args.saliency, (2,)):
        if not graph.has_node(int(node)) or not 0.0 <= saliency <= 1.0:
            raise ValueError(f"{args.saliency}: line {number}: node {int(node)} unknown or saliency {saliency} not in [0, 1]")
        graph.set_metadata(int(node), oasis.NodeMetadata(graph.metadata(int(node)).time, saliency))
    snapshot = graph.take_snapshot()
    lookahead = lookahead_poses(args.lookahead, graph.estimate(current))

    settings = oasis.ActiveSlamSettings({
        "depth_sigma": 0, "attitude_sigma": 0, "iterations": args.iterations, "budget_ms": args.budget_ms,
        "max_revisit_distance": args.max_revisit_distance, "seed": args.seed})
    marginal = oasis.CovarianceRecovery(snapshot).marginal(current)
    current_uncertainty = oasis.utility(marginal, settings["utility"])
    if not (current_uncertainty > 0 and math.isfinite(current_uncertainty)):
        raise RuntimeError(f"the current node {current} has no positive-definite covariance: is it the fixed node?")
    threshold = THRESHOLD_FACTOR * current_uncertainty
    settings = settings.with_values({"uncertainty_threshold": threshold})

    registry = oasis.PluginRegistry()
    registry.register_builtin_plugins()
    host = oasis.PluginHost()
    host.add(registry, "active_slam", settings)
    host.start_all()
    host.dispatch(snapshot)  # trains the saliency GP
    state = host.states()[0]
    if not state.enabled:
        raise RuntimeError(f"the planner failed: {state.failure}")
    result = host.active_slam().plan(current, lookahead)

    print(result.stats)
    print(f"action {result.action} ({result.status}): predicted U {result.predicted_uncertainty:.4g} over "
          f"{result.predicted_length:.2f} m (revisit {result.revisit_distance:.2f} m, "
          f"{result.expected_registrations:.2f} expected registrations); exploring: U "
          f"{result.explore_uncertainty:.4g}; threshold {threshold:.4g}")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(plan_json(result, current, current_uncertainty, threshold), f)
            f.write("\n")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except (ValueError, KeyError, RuntimeError, OSError) as error:
        print(f"plan_from_g2o: {error}", file=sys.stderr)
        sys.exit(1)
