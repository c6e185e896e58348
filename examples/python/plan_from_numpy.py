#!/usr/bin/env python3
"""Plans a revisit on the state of "another SLAM system": poses and an information matrix Λ
assembled by hand with NumPy and SciPy, handed to oasis through SnapshotBuilder.

    PYTHONPATH=build/python python3 examples/python/plan_from_numpy.py [--iterations=40]

The map: two 10 m tracklines 2 m apart (keyframes every 0.5 m, heading +x then −x), odometry
between neighbours, a prior on the first keyframe, and the depth and roll/pitch every keyframe
measures. Λ = Σ JᵀJ of those factors, linearized the way oasis does (tangent (δp, δθ), world
frame): for odometry T_b = T_a ∘ Δ with the same rotation, r = (δp_b − δp_a + [Δp]× δθ_a,
δθ_b − δθ_a) in world axes, whitened. The first trackline is salient, the second is not; the
vehicle is at the end of the second and looks ahead along a third.
"""

import argparse
import sys

import numpy as np
import scipy.sparse

import oasis

SPACING, TRACK, GAP = 0.5, 10.0, 2.0
ODOMETRY_SIGMA = np.array([0.05, 0.05, 0.01, 0.002, 0.002, 0.01])  # per 0.5 m step
DEPTH_SIGMA, ATTITUDE_SIGMA = 0.01, 0.002


def hat(v):
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def survey():
    """The keyframes' positions, yaw and saliency along two tracklines."""
    steps = int(TRACK / SPACING)
    positions, yaws, saliency = [], [], []
    for line, (y, yaw) in enumerate(((0.0, 0.0), (GAP, np.pi))):
        for k in range(steps + 1):
            x = k * SPACING if line == 0 else TRACK - k * SPACING
            positions.append([x, y, -5.0])
            yaws.append(yaw)
            saliency.append(0.9 if line == 0 else 0.1)
        if line == 0:  # the turn across to the next trackline
            for k in range(1, int(GAP / SPACING)):
                positions.append([TRACK, k * SPACING, -5.0])
                yaws.append(np.pi / 2)
                saliency.append(0.3)
    return np.array(positions), np.array(yaws), np.array(saliency)


def information(positions):
    """Λ of the odometry, the prior on node 0 and each keyframe's depth and roll/pitch."""
    n = len(positions)
    rows, cols, values = [], [], []

    def add(i, j, block):
        r, c = np.nonzero(block)
        rows.extend(6 * i + r)
        cols.extend(6 * j + c)
        values.extend(block[r, c])

    # Whitened in the vehicle frame, which is the world frame here up to yaw: σx = σy and
    # σroll = σpitch, and the vehicle is level, so the world axes whiten alike.
    whitening = np.diag(1.0 / ODOMETRY_SIGMA)
    for a in range(n - 1):
        step = positions[a + 1] - positions[a]
        J_a = np.block([[-np.eye(3), hat(step)], [np.zeros((3, 3)), -np.eye(3)]])
        J_b = np.eye(6)
        scale = np.linalg.norm(step) / SPACING  # the noise grows with the step's length
        W = whitening / np.sqrt(scale)
        for i, J_i in ((a, J_a), (a + 1, J_b)):
            for j, J_j in ((a, J_a), (a + 1, J_b)):
                add(i, j, (W @ J_i).T @ (W @ J_j))
    for i in range(n):  # depth (z) and roll/pitch (θx, θy) of every keyframe
        add(i, i, np.diag([0, 0, DEPTH_SIGMA ** -2, ATTITUDE_SIGMA ** -2, ATTITUDE_SIGMA ** -2, 0]))
    add(0, 0, np.eye(6) * 1e6)  # the prior: the gauge
    return scipy.sparse.csc_matrix((values, (rows, cols)), shape=(6 * n, 6 * n))


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--iterations", type=int, default=40)
    args = parser.parse_args(argv)

    positions, yaws, saliency = survey()
    builder = oasis.SnapshotBuilder()
    for i, (position, yaw) in enumerate(zip(positions, yaws)):
        rotation = [0.0, 0.0, np.sin(yaw / 2), np.cos(yaw / 2)]
        builder.add_node(i, oasis.Pose3(position, rotation), oasis.NodeMetadata(float(i), float(saliency[i])))
    builder.set_information(information(positions))
    builder.set_has_gauge(True)
    snapshot = builder.build()

    current = snapshot.num_nodes - 1
    here = snapshot.mean(current)
    sigma = oasis.CovarianceRecovery(snapshot).marginal(current)
    u_now = oasis.utility(sigma)
    # The nominal policy: across to a third trackline, then along it (heading +x).
    lookahead = [oasis.Pose3(here.translation + [0.0, 0.5 * k, 0.0], here.rotation) for k in range(1, 5)]
    lookahead += [oasis.Pose3(lookahead[-1].translation + [0.5 * k, 0.0, 0.0], [0, 0, 0, 1]) for k in range(1, 5)]

    registry = oasis.PluginRegistry()
    registry.register_builtin_plugins()
    host = oasis.PluginHost()
    settings = oasis.ActiveSlamSettings({"iterations": args.iterations, "budget_ms": 0, "uncertainty_threshold": 0.5 * u_now,
                                         "max_revisit_distance": 30, "odometry_sigma": list(ODOMETRY_SIGMA),
                                         "depth_sigma": DEPTH_SIGMA, "attitude_sigma": ATTITUDE_SIGMA})
    host.add(registry, "active_slam", settings)
    host.start_all()
    host.dispatch(snapshot)
    if not host.states()[0].enabled:
        raise RuntimeError(host.states()[0].failure)
    plan = host.active_slam().plan(current, lookahead)
    print(f"{snapshot.num_nodes} keyframes, Λ {snapshot.dimension}×{snapshot.dimension} with "
          f"{snapshot.information.nnz} non-zeros; current keyframe {current}: U {u_now:.4g}")
    print(plan.stats)
    print(f"action {plan.action}: predicted U {plan.predicted_uncertainty:.4g} over {plan.predicted_length:.2f} m "
          f"(exploring: U {plan.explore_uncertainty:.4g}); revisit {plan.revisit_distance:.2f} m, "
          f"{plan.expected_registrations:.2f} expected registrations")
    if plan.revisit_path:
        print("revisit through " + " ".join(f"({p.translation[0]:.1f}, {p.translation[1]:.1f})"
                                             for p in plan.revisit_path[::4]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
