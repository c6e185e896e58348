#!/usr/bin/env python3
"""Plans one active-SLAM planning event on a g2o pose graph from Python, as oasis_plan does.

    PYTHONPATH=build/python python3 examples/python/plan_from_g2o.py --graph=F.g2o --saliency=S.csv \
        --lookahead=L.csv [--current=ID] [--optimize] [--json=OUT.json] [--iterations=K] [--budget_ms=N] \
        [--max_revisit_distance=D | --d_upper=D] [--seed=K] [any planner setting: --KEY=VALUE]

The same inputs (read by the same code: oasis.read_saliency_csv, oasis.read_lookahead_csv),
flags, defaults, output and exit codes as oasis_plan (examples/plan/README.md): every planner
setting is a flag (oasis.ActiveSlamSettings.keys(); a bool as --KEY, --noKEY or --KEY=true); the
graph's last vertex is the current keyframe unless --current names one; a g2o graph has no depth
or attitude factors, so by default the planner's virtual poses get none either; the uncertainty
threshold is 1.5 times the current keyframe's U unless given. Prints the action, U and length, and
--json writes oasis_plan's keys. Exit codes: 0 ok, 1 bad input, 2 planning failure.
"""

import argparse
import json
import math
import sys

import oasis

THRESHOLD_FACTOR = 1.5  # U_upper = 1.5 U(current), oasis_plan's "auto" threshold
# Where oasis_plan's defaults differ from ActiveSlamSettings' (see the docstring).
PROGRAM_DEFAULTS = {"depth_sigma": "0", "attitude_sigma": "0", "uncertainty_threshold": "auto"}
EXIT_BAD_INPUT, EXIT_PLANNING_FAILURE = 1, 2


class PlanningFailure(Exception):
    """The inputs were valid but the event could not be planned (exit code 2)."""


def arguments(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--graph", required=True, help="g2o pose graph (VERTEX_SE3:QUAT, EDGE_SE3:QUAT, FIX)")
    parser.add_argument("--saliency", required=True, help="CSV of node_id,saliency")
    parser.add_argument("--lookahead", required=True, help="CSV of x,y,z[,qx,qy,qz,qw]")
    parser.add_argument("--current", type=int, help="the current keyframe (default: the last vertex)")
    parser.add_argument("--optimize", action="store_true", help="optimize the graph before planning")
    parser.add_argument("--json", help="write the plan here")
    settings = parser.add_argument_group("planner settings (ActiveSlamSettings)")
    for key in oasis.ActiveSlamSettings.keys():
        name, default = key["name"], PROGRAM_DEFAULTS.get(key["name"], key["default"])
        flags = [f"--{name}"] + (["--d_upper"] if name == "max_revisit_distance" else [])
        if key["is_bool"]:
            settings.add_argument(*flags, dest=name, nargs="?", const="true", help=f"{key['doc']} (default {default})")
            settings.add_argument(f"--no{name}", dest=name, action="store_const", const="false", help=argparse.SUPPRESS)
        else:
            settings.add_argument(*flags, dest=name, help=f"{key['doc']} (default {default})")
    return parser.parse_args(argv)


def plan_json(result, current, current_uncertainty, threshold):
    """oasis_plan's JSON (NaN as null, as it writes it)."""
    number = lambda x: x if math.isfinite(x) else None  # noqa: E731
    points = lambda poses: [[float(v) for v in pose.translation] for pose in poses]  # noqa: E731
    stats = result.stats
    return {
        "action": result.action, "status": result.status, "current_node": current,
        "current_uncertainty": number(current_uncertainty),
        "predicted_uncertainty": number(result.predicted_uncertainty),
        "predicted_length_m": number(result.predicted_length), "predicted_cost": number(result.predicted_cost),
        "revisit_distance_m": number(result.revisit_distance),
        "explore_uncertainty": number(result.explore_uncertainty), "explore_cost": number(result.explore_cost),
        "expected_registrations": number(result.expected_registrations), "threshold": number(threshold),
        "path": points(result.path), "revisit_path": points(result.revisit_path),
        "stats": {"candidates_propagated": stats.candidates_propagated,
                  "candidates_processed": stats.candidates_processed, "iterations": stats.iterations,
                  "vertices": stats.vertices, "edges": stats.edges, "total_seconds": number(stats.total_seconds),
                  "seconds_to_best": number(stats.seconds_to_best), "iterations_to_best": stats.iterations_to_best},
    }


def main(argv):
    args = arguments(argv)
    given = {key["name"]: getattr(args, key["name"]) for key in oasis.ActiveSlamSettings.keys()
             if getattr(args, key["name"]) is not None}
    values = {**PROGRAM_DEFAULTS, **given}
    auto_threshold = values["uncertainty_threshold"] == "auto"
    if auto_threshold:
        del values["uncertainty_threshold"]  # the default stands in until the current U is known
    settings = oasis.ActiveSlamSettings(values)

    graph = oasis.read_g2o(args.graph)
    if graph.num_nodes == 0:
        raise ValueError(f"{args.graph}: the graph has no vertex")
    current = args.current if args.current is not None else graph.node_ids[-1]
    if not graph.has_node(current):
        raise ValueError(f"--current: node {current} is not a vertex of {args.graph}")
    saliency = oasis.read_saliency_csv(args.saliency, graph.node_ids)
    if args.optimize:
        summary = graph.optimize()
        if not summary.usable:
            raise PlanningFailure(f"--optimize: the solver failed: {summary}")
        print(f"optimized: {summary}")
    for node, value in saliency:
        graph.set_metadata(node, oasis.NodeMetadata(graph.metadata(node).time, value))
    snapshot = graph.take_snapshot()
    lookahead = oasis.read_lookahead_csv(args.lookahead, graph.estimate(current))
    if graph.is_fixed(current):
        raise ValueError(f"--current: node {current} is fixed (the gauge): its covariance is zero; plan from a node "
                         "that moves")

    marginal = oasis.CovarianceRecovery(snapshot).marginal(current)
    current_uncertainty = oasis.utility(marginal, settings["utility"])
    if not (current_uncertainty > 0 and math.isfinite(current_uncertainty)):
        raise PlanningFailure(f"the current node {current} has no positive-definite covariance (U "
                              f"{current_uncertainty}): is it the fixed node?")
    if auto_threshold:
        settings = settings.with_values({"uncertainty_threshold": THRESHOLD_FACTOR * current_uncertainty})
    threshold = float(settings["uncertainty_threshold"])

    registry = oasis.PluginRegistry()
    registry.register_builtin_plugins()
    host = oasis.PluginHost()
    host.add(registry, "active_slam", settings)
    host.start_all()
    host.dispatch(snapshot)  # trains (and fits) the saliency GP
    state = host.states()[0]
    if not state.enabled:
        raise PlanningFailure(f"training the saliency GP: {state.failure}")
    result = host.active_slam().plan(current, lookahead)

    print(result.stats)
    print(f"action {result.action} ({result.status}): predicted U {result.predicted_uncertainty:.4g} over "
          f"{result.predicted_length:.2f} m (revisit {result.revisit_distance:.2f} m, "
          f"{result.expected_registrations:.2f} expected registrations); exploring: U "
          f"{result.explore_uncertainty:.4g}; threshold {threshold:.4g}")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(plan_json(result, current, current_uncertainty, threshold), f, allow_nan=False)
            f.write("\n")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except (ValueError, KeyError, OSError) as error:  # what the user gave
        print(f"plan_from_g2o: {error.args[0] if isinstance(error, KeyError) else error}", file=sys.stderr)
        sys.exit(EXIT_BAD_INPUT)
    except (PlanningFailure, RuntimeError) as error:
        print(f"plan_from_g2o: {error}", file=sys.stderr)
        sys.exit(EXIT_PLANNING_FAILURE)
