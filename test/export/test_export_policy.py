"""export_policy against the engine: the generated C (compiled with gcc) and
the ONNX graph (onnx_numpy_evaluator) on every step of test references,
played by the engine's policy controller (play_policy), within the float
rounding bound of ppo_tracking/export/rounding_bound.hpp. Run by ctest with
EXPORT_POLICY, PLAY_POLICY and PPO_TRACKING_SOURCE set."""
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import unittest

import numpy
import onnx

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import onnx_numpy_evaluator  # noqa: E402

SOURCE = os.environ.get("PPO_TRACKING_SOURCE", "")
EXPORT_POLICY = os.environ.get("EXPORT_POLICY", "")
PLAY_POLICY = os.environ.get("PLAY_POLICY", "")
POLICIES = [("smooth", "smooth_CPPO_run_00"), ("smooth", "smooth_GPPO1_run_00"),
            ("smooth", "smooth_RPPO1_run_00"), ("discontinuities", "discontinuities_RPPO3_run_00")]
# The C with the default tanh (rational) for every policy, with libm's tanhf
# for one; "<policy> <tanh>" names an export.
EXPORTS = [(experiment, policy, "rational") for experiment, policy in POLICIES] + [
    ("discontinuities", "discontinuities_RPPO3_run_00", "libm")]
TANH_ULPS = 8  # kTanhUlps of rounding_bound.hpp
REFERENCES = 3
WARNINGS = ["-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror"]


def weights_path(policy):
    return os.path.join(SOURCE, "docs", "results", "policies", policy + ".weights")


def run(command, **kwargs):
    return subprocess.run(command, check=True, capture_output=True, text=True, **kwargs)


class ExportedPolicy:
    """One policy exported to C (and ONNX, with the rational tanh) in a
    temporary folder, the C compiled into the harness, and the engine's steps
    on test references."""

    def __init__(self, experiment, policy, tanh, folder):
        self.folder = folder
        self.onnx = os.path.join(folder, "policy.onnx")
        onnx_option = ["--onnx", self.onnx] if tanh == "rational" else []
        run([EXPORT_POLICY, "--weights", weights_path(policy), "--c", folder, "--tanh", tanh,
             *onnx_option])
        self.source = os.path.join(folder, "ppo_policy.c")
        self.harness = os.path.join(folder, "harness")
        run(["gcc", *WARNINGS, "-O2", "-I", folder,
             os.path.join(SOURCE, "test", "export", "c_harness.c"), self.source,
             "-o", self.harness, "-lm"], cwd=folder)
        table = run([PLAY_POLICY, weights_path(policy), os.path.join(SOURCE, "config"),
                     experiment, str(REFERENCES)]).stdout
        self.rows = numpy.array([[float(x) for x in line.split()] for line in table.splitlines()])
        self.inputs = self.rows[:, :-2]
        self.engine = self.rows[:, -2]
        self.bound = self.rows[:, -1]

    def header(self):
        with open(os.path.join(self.folder, "ppo_policy.h"), encoding="utf-8") as f:
            return f.read()

    def macro(self, name):
        return int(re.search(rf"#define PPO_POLICY_{name} (\d+)", self.header()).group(1))

    def run_c(self, inputs):
        """T_cap and status of the generated function for each row of inputs."""
        text = "\n".join(" ".join(repr(float(x)) for x in row) for row in inputs) + "\n"
        lines = run([self.harness], input=text).stdout.splitlines()
        pairs = [line.split() for line in lines]
        return (numpy.array([float.fromhex(t) for t, _ in pairs]),
                numpy.array([int(s) for _, s in pairs]))


class ExportEqualityTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        if not (SOURCE and EXPORT_POLICY and PLAY_POLICY):
            raise unittest.SkipTest("EXPORT_POLICY, PLAY_POLICY, PPO_TRACKING_SOURCE unset")
        cls.temporary = tempfile.mkdtemp(prefix="export_policy_test_")
        cls.addClassCleanup(shutil.rmtree, cls.temporary, ignore_errors=True)
        cls.exported = {}
        for experiment, policy, tanh in EXPORTS:
            folder = os.path.join(cls.temporary, f"{policy}_{tanh}")
            os.mkdir(folder)
            cls.exported[f"{policy} {tanh}"] = ExportedPolicy(experiment, policy, tanh, folder)

    def report(self, what, key, difference, bound):
        print(f"\n{what} {key}: {len(difference)} steps, max |T_cap - engine| = "
              f"{difference.max():.3g} Nm, bound {bound.min():.3g} .. {bound.max():.3g} Nm, "
              f"max |T_cap| {numpy.abs(self.exported[key].engine).max():.4g} Nm", end="")

    def test_c_matches_the_engine_within_the_rounding_bound(self):
        for key, exported in self.exported.items():
            with self.subTest(export=key):
                t_cap, status = exported.run_c(exported.inputs)
                self.assertTrue((status == 0).all())
                difference = numpy.abs(t_cap - exported.engine)
                self.report("C", key, difference, exported.bound)
                self.assertEqual(len(t_cap), REFERENCES * 100)
                self.assertTrue((difference <= exported.bound).all(),
                                f"worst step {difference.argmax()}: {difference.max()} > "
                                f"{exported.bound[difference.argmax()]}")

    def test_onnx_matches_the_engine_within_the_rounding_bound(self):
        for _, policy in POLICIES:
            key = f"{policy} rational"
            with self.subTest(export=key):
                exported = self.exported[key]
                model = onnx.load(exported.onnx)
                onnx.checker.check_model(model, full_check=True)
                self.assertEqual([i.name for i in model.graph.input], ["state", "horizon"])
                self.assertEqual([o.name for o in model.graph.output], ["T_cap"])
                t_cap = onnx_numpy_evaluator.evaluate(model, {
                    "state": numpy.ascontiguousarray(exported.inputs[:, :2]),
                    "horizon": numpy.ascontiguousarray(exported.inputs[:, 2:])})["T_cap"]
                self.assertEqual(t_cap.shape, (len(exported.engine), 1))
                difference = numpy.abs(t_cap[:, 0].astype(numpy.float64) - exported.engine)
                self.report("ONNX", key, difference, exported.bound)
                self.assertTrue((difference <= exported.bound).all())

    def test_non_finite_inputs_give_zero_and_the_invalid_input_status(self):
        exported = self.exported["discontinuities_RPPO3_run_00 rational"]
        row = exported.inputs[0]
        invalid = []
        for column in range(len(row)):
            for value in (float("nan"), float("inf"), -float("inf"), 1e300):
                damaged = row.copy()
                damaged[column] = value
                invalid.append(damaged)
        t_cap, status = exported.run_c(numpy.array(invalid))
        self.assertTrue((t_cap == 0).all())
        self.assertTrue((status == exported.macro("INVALID_INPUT")).all())
        t_cap, status = exported.run_c(row[numpy.newaxis, :])
        self.assertEqual(status[0], exported.macro("OK"))

    def stack_use(self, exported, options):
        """gcc -fstack-usage of every function of the export (the entry point
        and its helpers, if not inlined): at least the deepest call chain."""
        folder = os.path.join(exported.folder, "stack" + "".join(options).replace("=", ""))
        os.mkdir(folder)
        run(["gcc", *WARNINGS, *options, "-fstack-usage", "-c", exported.source], cwd=folder)
        with open(os.path.join(folder, "ppo_policy.su"), encoding="utf-8") as f:
            return sum(int(line.split("\t")[1]) for line in f)

    def test_stack_use_is_within_the_stated_bound(self):
        for key, exported in self.exported.items():
            for options in (["-O0"], ["-O2"], ["-O3", "-march=native"]):
                with self.subTest(export=key, options=options):
                    used = self.stack_use(exported, options)
                    self.assertLessEqual(used, exported.macro("STACK_BYTES"))
                    self.assertGreater(used, 4 * 400)  # a buffer of the first layer

    def test_the_rational_tanh_is_within_the_bounds_assumption(self):
        exported = self.exported["smooth_RPPO1_run_00 rational"]
        program = os.path.join(exported.folder, "tanh_harness")
        run(["gcc", "-std=c99", "-O2", "-I", exported.folder,
             os.path.join(SOURCE, "test", "export", "tanh_harness.c"), "-o", program, "-lm"])
        worst = float(run([program]).stdout)
        print(f"\nrational tanh: max error {worst} ulp", end="")
        self.assertLessEqual(worst, TANH_ULPS)

    def test_compiles_freestanding_and_the_rational_tanh_needs_no_library(self):
        for key, exported in self.exported.items():
            with self.subTest(export=key):
                objects = os.path.join(exported.folder, "freestanding.o")
                run(["gcc", *WARNINGS, "-O2", "-ffreestanding", "-fno-builtin", "-c",
                     exported.source, "-o", objects])
                undefined = run(["nm", "-u", objects]).stdout.split()
                self.assertEqual(undefined, ["U", "tanhf"] if key.endswith("libm") else [])


def fnv1a64(data):
    value = 0xcbf29ce484222325
    for byte in data:
        value = ((value ^ byte) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return value


class ExportRefusalTest(unittest.TestCase):
    def setUp(self):
        if not (SOURCE and EXPORT_POLICY):
            self.skipTest("EXPORT_POLICY, PPO_TRACKING_SOURCE unset")
        self.folder = tempfile.mkdtemp(prefix="export_policy_refusal_")

    def tearDown(self):
        shutil.rmtree(self.folder, ignore_errors=True)

    def export(self, content):
        path = os.path.join(self.folder, "bad.weights")
        with open(path, "wb") as f:
            f.write(content)
        result = subprocess.run([EXPORT_POLICY, "--weights", path, "--c", self.folder],
                                capture_output=True, text=True)
        self.assertEqual(result.returncode, 2)
        self.assertFalse(os.path.exists(os.path.join(self.folder, "ppo_policy.c")))
        return result.stderr

    def original(self):
        with open(weights_path("smooth_RPPO1_run_00"), "rb") as f:
            return f.read()

    def test_a_damaged_file_gets_the_loaders_error(self):
        content = bytearray(self.original())
        content[100] ^= 0xFF
        self.assertIn("checksum mismatch (file damaged)", self.export(bytes(content)))
        self.assertIn("truncated", self.export(self.original()[:1000]))

    def test_an_unknown_layout_gets_the_loaders_error(self):
        content = self.original()
        header = 8 + 4 + 8  # magic, version, payload bytes
        (payload_bytes,) = struct.unpack_from("<Q", content, 12)
        payload = bytearray(content[header:header + payload_bytes])
        struct.pack_into("<i", payload, 0, 7)  # argument kind 7
        framed = content[:header] + bytes(payload) + struct.pack("<Q", fnv1a64(payload))
        self.assertIn("unknown argument kind 7", self.export(framed))


if __name__ == "__main__":
    unittest.main()
