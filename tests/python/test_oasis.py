"""The Python module `oasis`: every wrapped call once, bad input raising the right exception with
the library's message, marginals equal to the C++ ones, the plan of examples/python/plan_from_g2o.py
equal to oasis_plan's, and a simulated survey equal to oasis_survey's.

ctest runs it (tests/CMakeLists.txt) with PYTHONPATH at build/python and OASIS_BIN_DIR (the
programs), OASIS_SOURCE_DIR and OASIS_SCRATCH_DIR set."""

import json
import math
import os
import shutil
import subprocess
import sys
import unittest

import numpy as np

import oasis

try:
    import scipy.sparse
except ImportError:  # Λ crosses as scipy.sparse; those tests need SciPy
    scipy = None

BIN_DIR = os.environ["OASIS_BIN_DIR"]
SOURCE_DIR = os.environ["OASIS_SOURCE_DIR"]
SCRATCH = os.environ["OASIS_SCRATCH_DIR"]
ROTATION_180_Z = [0.0, 0.0, 1.0, 0.0]  # [qx, qy, qz, qw]


def run(program, *arguments):
    result = subprocess.run([os.path.join(BIN_DIR, program), *arguments], capture_output=True, text=True,
                            timeout=600, env=dict(os.environ, OPENBLAS_NUM_THREADS="1"))
    if result.returncode != 0:
        raise AssertionError(f"{program} failed ({result.returncode}):\n{result.stdout}\n{result.stderr}")
    return result.stdout


def scratch(name):
    path = os.path.join(SCRATCH, name)
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def chain_graph(n=5):
    """Nodes 0…n−1 one metre apart along x, a prior on 0, odometry between neighbours."""
    graph = oasis.PoseGraph()
    for i in range(n):
        graph.add_node(i, oasis.Pose3([float(i), 0.0, 0.0]), oasis.NodeMetadata(time=float(i), local_saliency=0.5))
    graph.add_prior(0, oasis.Pose3(), np.eye(6) * 1e4)
    for i in range(n - 1):
        graph.add_relative_pose(i, i + 1, oasis.Pose3([1.0, 0.0, 0.0]), np.diag([400.0] * 3 + [2500.0] * 3))
    return graph


# The flags scripts/plan_example gives oasis_plan.
PLAN_EXAMPLE_FLAGS = ["--optimize", "--iterations=15", "--budget_ms=0", "--max_revisit_distance=12", "--seed=1"]


def plan_example(directory):
    """scripts/plan_example's inputs (a generated lawnmower survey, its saliency, a look-ahead) and
    oasis_plan's plan.json for them, in `directory`."""
    subprocess.run([os.path.join(SOURCE_DIR, "scripts", "plan_example")], check=True, capture_output=True,
                   timeout=600, env=dict(os.environ, OASIS_BIN=BIN_DIR, OASIS_OUT=directory, OPENBLAS_NUM_THREADS="1"))
    return tuple(os.path.join(directory, name) for name in ("survey.g2o", "saliency.csv", "lookahead.csv"))


class Pose3Test(unittest.TestCase):
    def test_operations(self):
        a = oasis.Pose3([1.0, 2.0, 3.0], ROTATION_180_Z)
        np.testing.assert_array_equal(a.translation, [1.0, 2.0, 3.0])
        np.testing.assert_array_equal(a.rotation, ROTATION_180_Z)
        np.testing.assert_allclose(a.rotation_matrix(), np.diag([-1.0, -1.0, 1.0]), atol=1e-15)
        np.testing.assert_allclose(a.transform_point([1.0, 0.0, 0.0]), [0.0, 2.0, 3.0], atol=1e-15)
        np.testing.assert_allclose((a * a.inverse()).translation, np.zeros(3), atol=1e-15)
        np.testing.assert_array_equal(oasis.Pose3.identity().to_parameters(), [0, 0, 0, 0, 0, 0, 1])
        np.testing.assert_array_equal(oasis.Pose3.from_parameters(a.to_parameters()).to_parameters(),
                                      a.to_parameters())
        delta = np.array([0.1, -0.2, 0.3, 0.01, 0.02, -0.03])
        np.testing.assert_allclose(a.plus(delta).minus(a), delta, atol=1e-14)
        self.assertIn("Pose3(translation=[1, 2, 3]", repr(a))

    def test_refuses_a_quaternion_that_is_not_unit(self):
        with self.assertRaisesRegex(ValueError, "Pose3 must be finite with a unit quaternion"):
            oasis.Pose3([0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 2.0])
        with self.assertRaises(ValueError):
            oasis.Pose3.from_parameters([math.nan, 0, 0, 0, 0, 0, 1])

    def test_metadata_and_utility(self):
        metadata = oasis.NodeMetadata()
        self.assertTrue(math.isnan(metadata.time) and math.isnan(metadata.local_saliency))
        covariance = np.diag([1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
        self.assertAlmostEqual(oasis.utility(covariance), 720.0 ** (1 / 6), places=12)
        self.assertAlmostEqual(oasis.utility(covariance, "trace"), 3.5, places=12)
        with self.assertRaisesRegex(ValueError, "'volume'"):
            oasis.utility(covariance, "volume")


class PoseGraphTest(unittest.TestCase):
    def test_builds_optimizes_and_snapshots(self):
        graph = chain_graph()
        T_v_c = oasis.Pose3([0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0])  # looking down
        graph.add_depth(2, 0.0, 1e4)
        graph.add_attitude(3, 0.0, 0.0, np.eye(2) * 1e5)
        registration = graph.add_camera_registration(0, 4, 0.0, 0.0, [0.0, 0.0, 0.0, 1.0], np.eye(5) * 100.0, T_v_c,
                                                     loss="huber", loss_scale=1.0)
        self.assertEqual(registration, 7)  # prior, 4 odometry, depth, attitude, then this
        graph.set_estimate(4, oasis.Pose3([4.2, 0.1, 0.0]))
        graph.set_metadata(4, oasis.NodeMetadata(4.0, 0.75))
        self.assertEqual(graph.metadata(4).local_saliency, 0.75)
        self.assertTrue(graph.has_node(4) and not graph.has_node(5))
        self.assertEqual(graph.node_ids, [0, 1, 2, 3, 4])
        self.assertEqual((graph.num_nodes, graph.num_factors), (5, 8))
        self.assertTrue(graph.has_gauge)
        revision = graph.revision
        cost = graph.cost()
        summary = graph.optimize(max_iterations=50)
        self.assertTrue(summary.usable)
        self.assertEqual(summary.initial_cost, cost)
        self.assertLess(summary.final_cost, cost)
        self.assertGreater(graph.revision, revision)
        self.assertIn("cost", str(summary))
        self.assertLess(abs(graph.estimate(4).translation[1]), 0.1)
        graph.set_fixed(0)
        self.assertTrue(graph.is_fixed(0))
        snapshot = graph.take_snapshot()
        self.assertEqual(snapshot.num_nodes, 5)
        self.assertEqual(snapshot.fixed_node_indices, [0])

    def test_bad_input_raises_with_the_message(self):
        graph = chain_graph(2)
        with self.assertRaisesRegex(RuntimeError, "node 1 is already in the graph"):  # AlreadyExists
            graph.add_node(1, oasis.Pose3())
        with self.assertRaises(KeyError) as missing:
            graph.estimate(9)
        self.assertIn("9", missing.exception.args[0])
        with self.assertRaises(KeyError):
            graph.add_relative_pose(0, 9, oasis.Pose3(), np.eye(6))
        with self.assertRaisesRegex(ValueError, "positive definite"):
            graph.add_relative_pose(0, 1, oasis.Pose3(), -np.eye(6))
        with self.assertRaisesRegex(ValueError, "loss must be none, huber or cauchy, got 'tukey'"):
            graph.add_relative_pose(0, 1, oasis.Pose3(), np.eye(6), loss="tukey")
        with self.assertRaises(ValueError):
            graph.add_depth(0, math.inf, 1.0)
        with self.assertRaisesRegex(RuntimeError, "gauge"):
            ungauged = oasis.PoseGraph()
            ungauged.add_node(0, oasis.Pose3())
            ungauged.optimize()


class G2oTest(unittest.TestCase):
    def test_writes_and_reads_back_exactly(self):
        directory = scratch("g2o")
        graph = chain_graph()
        graph.add_depth(1, 0.0, 1.0)
        path = os.path.join(directory, "chain.g2o")
        self.assertEqual(oasis.write_g2o(graph, path), 2)  # the prior and the depth factor
        read = oasis.read_g2o(path)
        self.assertEqual(read.node_ids, graph.node_ids)
        self.assertEqual(read.num_factors, 4)
        for node in graph.node_ids:
            np.testing.assert_array_equal(read.estimate(node).to_parameters(), graph.estimate(node).to_parameters())

    def test_bad_files_name_the_line(self):
        directory = scratch("g2o-bad")
        path = os.path.join(directory, "bad.g2o")
        with open(path, "w") as f:
            f.write("VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1\nVERTEX_SE3:QUAT 1 abc 0 0 0 0 0 1\n")
        with self.assertRaisesRegex(ValueError, "line 2"):
            oasis.read_g2o(path)
        with self.assertRaisesRegex(ValueError, "information"):
            oasis.read_g2o(path, information="lenient")
        with self.assertRaises(KeyError):
            oasis.read_g2o(os.path.join(directory, "none.g2o"))
        unwritable = os.path.join(directory, "no-such-dir", "out.g2o")
        with self.assertRaisesRegex(RuntimeError, f"cannot write {unwritable}"):
            oasis.write_g2o(chain_graph(), unwritable)


@unittest.skipIf(scipy is None, "needs SciPy (Debian: python3-scipy): Λ crosses as scipy.sparse")
class SnapshotTest(unittest.TestCase):
    def builder(self):
        """Three nodes with Λ given whole (a chain with a prior on node 10)."""
        builder = oasis.SnapshotBuilder()
        for k, node in enumerate((10, 11, 12)):
            builder.add_node(node, oasis.Pose3([float(k), 0.0, 0.0]), oasis.NodeMetadata(local_saliency=0.2 * k))
        information = np.zeros((18, 18))
        for a in range(2):  # odometry between neighbours, information 100 I
            block = slice(6 * a, 6 * a + 12)
            information[block, block] += np.kron(np.array([[1.0, -1.0], [-1.0, 1.0]]), np.eye(6) * 100.0)
        information[:6, :6] += np.eye(6) * 1e3  # the prior
        return builder, information

    def test_builds_and_reads_a_snapshot(self):
        builder, information = self.builder()
        builder.set_information(scipy.sparse.csc_matrix(information))
        builder.add_information_block(11, 12, np.eye(6))  # adds to Λ_11,12 and Λ_12,11
        builder.set_revision(7)
        builder.set_has_gauge(True)
        self.assertEqual(builder.num_nodes, 3)
        snapshot = builder.build()
        expected = information.copy()
        expected[6:12, 12:18] += np.eye(6)
        expected[12:18, 6:12] += np.eye(6)
        self.assertTrue(scipy.sparse.issparse(snapshot.information))
        np.testing.assert_array_equal(snapshot.information.toarray(), expected)
        self.assertEqual((snapshot.revision, snapshot.num_nodes, snapshot.dimension), (7, 3, 18))
        self.assertEqual(snapshot.node_ids, [10, 11, 12])
        self.assertTrue(snapshot.has_gauge)
        self.assertEqual(snapshot.index_of(12), 2)
        self.assertEqual(snapshot.node_id(1), 11)
        np.testing.assert_array_equal(snapshot.mean(2).translation, [2.0, 0.0, 0.0])
        self.assertAlmostEqual(snapshot.metadata(1).local_saliency, 0.2)
        self.assertFalse(snapshot.is_fixed(0))
        np.testing.assert_array_equal(snapshot.information_block(1, 2), expected[6:12, 12:18])
        self.assertEqual(snapshot.fixed_node_indices, [])

    def test_malformed_and_non_canonical_sparse_information(self):
        builder, information = self.builder()
        corrupt = scipy.sparse.csc_matrix(information)
        corrupt.indices[5] = 10 ** 8  # an index array SciPy builds without a full check
        with self.assertRaisesRegex(ValueError, "index"):
            builder.set_information(corrupt)
        # Unsorted rows and duplicate entries (a valid matrix, not canonical): summed, in order.
        rows, cols = np.nonzero(information)
        values = information[rows, cols]
        order = np.random.default_rng(1).permutation(len(values))
        halves = scipy.sparse.csc_matrix((np.r_[values[order] / 2, values[order] / 2],
                                          (np.r_[rows[order], rows[order]], np.r_[cols[order], cols[order]])),
                                         shape=information.shape)
        builder.set_information(halves)
        builder.set_has_gauge(True)
        snapshot = builder.build()
        np.testing.assert_allclose(snapshot.information.toarray(), information, rtol=1e-15)
        np.testing.assert_allclose(snapshot.information_block(0, 1), information[0:6, 6:12], rtol=1e-15)
        builder.set_information(information)  # a dense array is taken too
        np.testing.assert_array_equal(builder.build().information.toarray(), information)

    def test_covariance_recovery_equals_the_dense_inverse(self):
        builder, information = self.builder()
        builder.set_information(scipy.sparse.csc_matrix(information))
        builder.set_has_gauge(True)
        covariance = oasis.CovarianceRecovery(builder.build())
        sigma = np.linalg.inv(information)
        np.testing.assert_allclose(covariance.marginal(12), sigma[12:18, 12:18], rtol=1e-12)
        np.testing.assert_allclose(covariance.block_column(11), sigma[:, 6:12], rtol=1e-12, atol=1e-18)
        np.testing.assert_allclose(covariance.joint_marginal([12, 10]),
                                   sigma[np.r_[12:18, 0:6]][:, np.r_[12:18, 0:6]], rtol=1e-12, atol=1e-18)
        np.testing.assert_allclose(covariance.cross_covariance([10], [11, 12]), sigma[0:6, 6:18], rtol=1e-12,
                                   atol=1e-18)
        self.assertTrue(0.0 < covariance.reciprocal_condition_estimate() <= 1.0)
        self.assertGreater(covariance.factor_non_zeros(), 0)
        self.assertEqual(covariance.snapshot.num_nodes, 3)

    def test_bad_input_raises_with_the_message(self):
        builder, information = self.builder()
        with self.assertRaisesRegex(ValueError, "18"):
            builder.set_information(scipy.sparse.csc_matrix(information[:12, :12]))
        with self.assertRaises(KeyError):
            builder.add_information_block(10, 99, np.eye(6))
        with self.assertRaises(KeyError):
            builder.mark_fixed(99)
        with self.assertRaisesRegex(RuntimeError, "10"):  # AlreadyExists
            builder.add_node(10, oasis.Pose3())
        with self.assertRaisesRegex(RuntimeError, "without nodes"):
            oasis.SnapshotBuilder().build()
        builder.set_information(scipy.sparse.csc_matrix(information))
        snapshot = builder.build()  # no gauge given
        with self.assertRaisesRegex(RuntimeError, "singular"):
            oasis.CovarianceRecovery(snapshot)
        with self.assertRaises(IndexError):
            snapshot.mean(3)
        with self.assertRaises(KeyError):
            snapshot.index_of(99)
        builder.set_has_gauge(True)
        with self.assertRaises(KeyError):
            oasis.CovarianceRecovery(builder.build()).marginal(99)

    def test_marginals_equal_the_cpp_ones(self):
        """On a generated lawnmower survey, optimized, against oasis_marginals_reference (C++)."""
        graph_file, _, _ = plan_example(scratch("marginals"))
        reference = {}
        for line in run("oasis_marginals_reference", graph_file, "--optimize").splitlines():
            fields = line.split()
            reference[int(fields[0])] = np.array([float(x) for x in fields[1:]]).reshape(6, 6)
        graph = oasis.read_g2o(graph_file)
        graph.optimize()
        covariance = oasis.CovarianceRecovery(graph.take_snapshot())
        self.assertEqual(sorted(reference), sorted(graph.node_ids))
        for node, expected in reference.items():
            np.testing.assert_allclose(covariance.marginal(node), expected, rtol=1e-12, atol=0.0,
                                       err_msg=f"node {node}")


class SettingsTest(unittest.TestCase):
    def test_values_keys_and_round_trip(self):
        defaults = oasis.ActiveSlamSettings()
        names = [key["name"] for key in oasis.ActiveSlamSettings.keys()]
        self.assertIn("max_revisit_distance", names)
        self.assertEqual(defaults["iterations"], next(k["default"] for k in oasis.ActiveSlamSettings.keys()
                                                      if k["name"] == "iterations"))
        settings = oasis.ActiveSlamSettings({"iterations": 15, "budget_ms": 0, "alpha": 0.75, "warm_start": True,
                                             "odometry_sigma": [0.1, 0.1, 0.02, 0.004, 0.004, 0.02]})
        self.assertEqual(settings["iterations"], "15")
        self.assertEqual(settings["warm_start"], "true")
        self.assertEqual(settings["odometry_sigma"], "0.1,0.1,0.02,0.004,0.004,0.02")
        self.assertEqual(oasis.ActiveSlamSettings(settings.to_config()), settings)
        self.assertNotEqual(settings, defaults)
        self.assertEqual(settings.with_values({"alpha": 0.9})["alpha"], "0.9")
        settings.validate()
        self.assertIn("alpha=0.75", repr(settings))
        exact = 1.0 / 3.0
        self.assertEqual(float(settings.with_values({"uncertainty_threshold": exact})["uncertainty_threshold"]), exact)

    def test_numpy_values_and_comparisons(self):
        settings = oasis.ActiveSlamSettings({"alpha": np.float64(0.75), "iterations": np.int64(7),
                                             "warm_start": np.bool_(True),
                                             "odometry_sigma": list(np.array([0.1, 0.1, 0.02, 0.004, 0.004, 0.02]))})
        self.assertEqual((settings["alpha"], settings["iterations"], settings["warm_start"]), ("0.75", "7", "true"))
        self.assertEqual(settings["odometry_sigma"], "0.1,0.1,0.02,0.004,0.004,0.02")
        self.assertFalse(settings == 5)

    def test_bad_values_name_the_key(self):
        nested = []
        nested.append(nested)  # a list that holds itself
        with self.assertRaisesRegex(ValueError, "config key 'alpha': a list of lists is not a setting"):
            oasis.ActiveSlamSettings({"alpha": nested})
        with self.assertRaisesRegex(ValueError, "config key 'alpha': a value must be a number"):
            oasis.ActiveSlamSettings({"alpha": {"a": 1}})
        with self.assertRaisesRegex(ValueError, "alpha"):
            oasis.ActiveSlamSettings({"alpha": "1.5x"})
        with self.assertRaisesRegex(ValueError, "never read.*'iteratons'"):
            oasis.ActiveSlamSettings({"iteratons": 3})
        with self.assertRaises(KeyError):
            oasis.ActiveSlamSettings()["iteratons"]


@unittest.skipIf(scipy is None, "needs SciPy")
class PlannerTest(unittest.TestCase):
    def test_plans_through_the_registry_and_host(self):
        directory = scratch("planner")
        graph_file, _, _ = plan_example(directory)
        graph = oasis.read_g2o(graph_file)
        graph.optimize()
        for node in graph.node_ids:
            x = graph.estimate(node).translation[0]
            graph.set_metadata(node, oasis.NodeMetadata(float(node), 0.9 if x > 3.5 else 0.1))
        snapshot = graph.take_snapshot()
        registry = oasis.PluginRegistry()
        registry.register_builtin_plugins()
        self.assertIn("active_slam", registry.names())
        self.assertIn("active_slam", registry)
        host = oasis.PluginHost()
        with self.assertRaisesRegex(KeyError, "no plugin 'nope'"):
            host.add(registry, "nope")
        with self.assertRaisesRegex(ValueError, "alpha"):
            host.add(registry, "active_slam", {"alpha": 7})
        settings = oasis.ActiveSlamSettings({"iterations": 10, "budget_ms": 0, "depth_sigma": 0, "attitude_sigma": 0,
                                             "uncertainty_threshold": 1e-4, "max_revisit_distance": 12})
        host.add(registry, "active_slam", settings)
        self.assertEqual(host.num_plugins, 1)
        plugin = host.active_slam()
        current = graph.node_ids[-1]
        here = graph.estimate(current)
        lookahead = [oasis.Pose3(here.translation + [0.0, 0.5 * k, 0.0], here.rotation) for k in range(1, 5)]
        with self.assertRaisesRegex(RuntimeError, "snapshot"):
            plugin.plan(current, lookahead)  # before the first snapshot
        host.start_all()
        host.dispatch(snapshot)
        state = host.states()[0]
        self.assertTrue(state.enabled and state.running, str(state))
        self.assertEqual(state.snapshots_delivered, 1)
        self.assertEqual(plugin.settings, settings)
        self.assertEqual(plugin.snapshot.num_nodes, snapshot.num_nodes)
        mean, variance, relative = plugin.predict_saliency(here.translation)
        self.assertTrue(0.0 <= relative <= 1.0 and variance >= 0.0 and math.isfinite(mean))
        plugin.record_registration_attempt(0.9, 0.8, True)
        plugin.record_registration_attempt(0.9, 0.1, False, position=here.translation)
        with self.assertRaisesRegex(ValueError, "1.5"):
            plugin.record_registration_attempt(1.5, 0.1, False)
        result = plugin.plan(current, lookahead)
        self.assertIn(result.action, ("explore", "revisit"))
        self.assertEqual(result.status, "iterations done")
        self.assertEqual(result.stats.iterations, 10)
        self.assertGreater(result.predicted_uncertainty, 0.0)
        self.assertGreater(result.predicted_length, 0.0)
        self.assertTrue(all(isinstance(pose, oasis.Pose3) for pose in result.path))
        self.assertIn("iterations", str(result.stats))
        for field in ("weighted_uncertainty", "predicted_cost", "revisit_distance", "explore_uncertainty",
                      "explore_cost", "expected_registrations", "horizon_uncertainty",
                      "explore_horizon_uncertainty"):
            self.assertTrue(math.isfinite(getattr(result, field)), field)
        self.assertEqual(len(result.revisit_path) > 0, result.action == "revisit")
        with self.assertRaisesRegex(KeyError, "current|99"):
            plugin.plan(99, lookahead)
        with self.assertRaisesRegex(ValueError, "nominal policy"):  # millions of poses otherwise
            plugin.plan(current, lookahead + [oasis.Pose3([1e6, 0.0, 0.0])])
        with self.assertRaisesRegex(KeyError, "no active SLAM plugin 'other'"):
            host.active_slam("other")
        host.stop_all()
        self.assertFalse(host.states()[0].running)

    def plans(self, directory, flags, name):
        """oasis_plan's and plan_from_g2o.py's JSON and exit codes for the same flags."""
        example = os.path.join(SOURCE_DIR, "examples", "python", "plan_from_g2o.py")
        cpp_json, py_json = os.path.join(directory, f"{name}-cpp.json"), os.path.join(directory, f"{name}-py.json")
        cpp = subprocess.run([os.path.join(BIN_DIR, "oasis_plan"), *flags, f"--json={cpp_json}"], capture_output=True,
                             text=True, timeout=600, env=dict(os.environ, OPENBLAS_NUM_THREADS="1"))
        py = subprocess.run([sys.executable, example, *[f.replace("--max_revisit_distance", "--d_upper") for f in flags],
                             f"--json={py_json}"], capture_output=True, text=True, timeout=600)
        reports = []
        for path, result in ((cpp_json, cpp), (py_json, py)):
            if result.returncode == 0:
                with open(path) as f:
                    reports.append(json.load(f))
            else:
                reports.append(None)
        return (cpp.returncode, py.returncode), reports, py.stderr

    def test_the_example_plans_as_oasis_plan(self):
        """On scripts/plan_example's inputs with its flags (--max_revisit_distance given as --d_upper), and with
        more planner settings as flags."""
        directory = scratch("plan-example")
        graph, saliency, lookahead = plan_example(directory)
        inputs = [f"--graph={graph}", f"--saliency={saliency}", f"--lookahead={lookahead}"]
        for name, extra in (("example", []), ("settings", ["--alpha=0.75", "--noprune_dominated", "--seed=3"])):
            with self.subTest(flags=name):
                codes, (cpp, py), stderr = self.plans(directory, inputs + PLAN_EXAMPLE_FLAGS + extra, name)
                self.assertEqual(codes, (0, 0), stderr)
                self.assertEqual(sorted(py), sorted(cpp))
                self.assertEqual(py["action"], cpp["action"])
                self.assertEqual(py["predicted_uncertainty"], cpp["predicted_uncertainty"])
                self.assertEqual(py["predicted_length_m"], cpp["predicted_length_m"])
                for key in cpp:
                    if key != "stats":
                        self.assertEqual(py[key], cpp[key], key)
                for key, value in cpp["stats"].items():
                    if "seconds" not in key:
                        self.assertEqual(py["stats"][key], value, key)
        # Bad input: exit code 1 from both, and the message names what is wrong.
        with open(saliency) as f:
            first = f.readline()
        twice = os.path.join(directory, "twice.csv")
        with open(twice, "w") as f:
            f.write(first + first)
        bad = [f"--graph={graph}", f"--saliency={twice}", f"--lookahead={lookahead}"]
        codes, _, stderr = self.plans(directory, bad, "bad")
        self.assertEqual(codes, (1, 1))
        self.assertIn("listed twice", stderr)

    def test_reads_oasis_plans_input_files(self):
        directory = scratch("plan-inputs")
        _, saliency, lookahead = plan_example(directory)
        values = oasis.read_saliency_csv(saliency, list(range(39)))
        self.assertEqual(len(values), 39)
        self.assertEqual(values[0], (0, 0.1))
        poses = oasis.read_lookahead_csv(lookahead, oasis.Pose3([6.0, 4.0, -5.0]))
        self.assertEqual(len(poses), 7)
        np.testing.assert_array_equal(poses[4].rotation, ROTATION_180_Z)
        with self.assertRaisesRegex(ValueError, "line 1: node 0 is not a vertex of the graph"):
            oasis.read_saliency_csv(saliency, [1, 2])
        with self.assertRaises(KeyError):
            oasis.read_lookahead_csv(os.path.join(directory, "none.csv"), oasis.Pose3())
        with self.assertRaisesRegex(ValueError, "1 mm"):
            oasis.read_lookahead_csv(lookahead, oasis.Pose3([6.0, 4.5, -5.0]))  # the first pose is the start

    def test_the_numpy_example_plans(self):
        example = os.path.join(SOURCE_DIR, "examples", "python", "plan_from_numpy.py")
        result = subprocess.run([sys.executable, example, "--iterations=8"], capture_output=True, text=True,
                                timeout=600)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertRegex(result.stdout, r"45 keyframes, Λ 270×270")
        self.assertRegex(result.stdout, r"action (explore|revisit): predicted U")


def tiny_scenario(directory, extra=""):
    """A 4 m × 1.2 m basin-band survey (seconds to simulate), as a scenario file in `directory`."""
    path = os.path.join(directory, "tiny.scenario")
    with open(path, "w") as f:
        f.write("base = basin-band\nname = tiny\nlength_u = 4\nlength_v = 1.2\nbudget_ms = 0\n"
                "uncertainty_threshold = 2e-5\n" + extra)
    return path


class SimulatorTest(unittest.TestCase):
    def test_a_survey_equals_oasis_surveys(self):
        directory = scratch("survey")
        scenario = tiny_scenario(directory, "iterations = 4\n")
        self.assertIn("basin-band", oasis.builtin_scenarios())
        out = os.path.join(directory, "python")
        summary = oasis.run_survey(scenario_file=scenario, strategy="proposed", seed=2, out=out)
        run("oasis_survey", f"--scenario_file={scenario}", "--strategy=proposed", "--seed=2",
            f"--out={os.path.join(directory, 'cpp')}")
        with open(os.path.join(directory, "cpp", "summary.json")) as f:
            cpp = json.load(f)
        for key in ("path_length_m", "exploration_mean_uncertainty_fraction", "loop_closures", "revisits",
                    "keyframes", "final_rmse_m"):
            self.assertEqual(summary[key], cpp[key], key)
        self.assertEqual(summary["strategy"], "proposed")
        for file in ("summary.json", "trajectory.csv", "uncertainty.csv", "track.csv", "loop_closures.csv",
                     "saliency_map.csv", "pictures.json"):
            self.assertTrue(os.path.isfile(os.path.join(out, file)), file)
        with open(os.path.join(out, "trajectory.csv")) as a, open(os.path.join(directory, "cpp", "trajectory.csv")) as b:
            self.assertEqual(a.read(), b.read())
        self.assertGreater(len(summary["planning_events"]), 0)
        with open(os.path.join(out, "summary.json")) as f:
            self.assertEqual(summary, json.load(f))

    def test_a_comparison_equals_oasis_compares(self):
        directory = scratch("comparison")
        scenario = tiny_scenario(directory)
        out = os.path.join(directory, "python")
        report = oasis.run_comparison(scenario_file=scenario, strategies=["pdn", "proposed"], seeds=[1, 2],
                                       planner={"iterations": 4}, out=out, jobs=2)
        run("oasis_compare", f"--scenario_file={scenario}", "--strategies=pdn,proposed", "--seeds=1,2",
            "--iterations=4", "--jobs=2", f"--out={os.path.join(directory, 'cpp')}")

        def without_times(value):
            if isinstance(value, dict):
                return {k: without_times(v) for k, v in value.items() if "seconds" not in k}
            if isinstance(value, list):
                return [without_times(v) for v in value]
            return value

        with open(os.path.join(out, "compare.json")) as a, open(os.path.join(directory, "cpp", "compare.json")) as b:
            python_report, cpp_report = json.load(a), json.load(b)
        self.assertEqual(without_times(python_report), without_times(cpp_report))
        self.assertEqual(report, python_report)  # what it returns is what it wrote
        self.assertEqual(sorted(report["strategies"]), ["pdn", "proposed"])
        self.assertTrue(os.path.isfile(os.path.join(out, "proposed-seed2", "saliency_map.csv")))
        with self.assertRaisesRegex(ValueError, "at least one strategy and one seed"):
            oasis.run_comparison(scenario="basin-band", seeds=[])
        with self.assertRaisesRegex(ValueError, "jobs must be >= 0"):
            oasis.run_comparison(scenario="basin-band", jobs=-1)

    def test_bad_input_raises_with_the_message(self):
        with self.assertRaisesRegex(ValueError, "'zigzag'"):
            oasis.run_survey(scenario="basin-band", strategy="zigzag")
        with self.assertRaisesRegex(KeyError, "unknown scenario 'atlantis'"):
            oasis.run_survey(scenario="atlantis")
        with self.assertRaisesRegex(ValueError, "iteratons"):
            oasis.run_survey(scenario="basin-band", planner={"iteratons": 3})
        with self.assertRaisesRegex(ValueError, "planner key 'footprint' is taken from the scenario"):
            oasis.run_survey(scenario="basin-band", planner={"footprint": 3})


if __name__ == "__main__":
    unittest.main()
