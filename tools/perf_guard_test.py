"""perf_guard on a fake benchmark binary with known times: a ratio at or above
its floor passes, one below fails naming the benchmark and both figures, and
bad tables get clear errors."""

import contextlib
import io
import os
import stat
import tempfile
import unittest

import perf_guard

# Prints Google Benchmark JSON: Simd runs in 10 ns, Scalar in 80 ns (ratio 8),
# Other_Simd in 20 ns (ratio 4 against Scalar).
FAKE = """#!/usr/bin/env python3
import json
def runs(name, t):
    return [{"name": name, "run_type": "iteration", "cpu_time": t, "time_unit": "ns"}] * 3
print(json.dumps({"benchmarks": runs("BM_X_Simd/AVX2", 10.0) + runs("BM_X_Scalar", 80.0)
                  + runs("BM_Other_Simd/AVX2", 20.0)}))
"""


class PerfGuardTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()
        binary = os.path.join(self.dir, "fake_benchmark")
        with open(binary, "w") as f:
            f.write(FAKE)
        os.chmod(binary, os.stat(binary).st_mode | stat.S_IEXEC)

    def guard(self, table):
        floors = os.path.join(self.dir, "floors.txt")
        with open(floors, "w") as f:
            f.write(table)
        out, err = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = perf_guard.main([f"--floors={floors}", f"--bin_dir={self.dir}"])
        return code, out.getvalue(), err.getvalue()

    def test_ratios_at_or_above_their_floors_pass(self):
        code, out, err = self.guard("fake_benchmark BM_X_Simd/AVX2 BM_X_Scalar 8.0\n"
                                    "fake_benchmark BM_Other_Simd/AVX2 BM_X_Scalar 2\n")
        self.assertEqual(code, 0, err)
        self.assertIn("2 of 2 ratios", out)

    def test_a_ratio_below_its_floor_fails_naming_both_figures(self):
        code, out, err = self.guard("fake_benchmark BM_X_Simd/AVX2 BM_X_Scalar 2.0\n"
                                    "fake_benchmark BM_Other_Simd/AVX2 BM_X_Scalar 5.0\n")
        self.assertEqual(code, 1)
        self.assertIn("FAILED BM_Other_Simd/AVX2: SIMD/scalar ratio 4.00 is below its floor 5.00",
                      err)
        self.assertNotIn("BM_X_Simd/AVX2: SIMD", err)

    def test_missing_targets_are_skipped_not_failed(self):
        code, out, err = self.guard("fake_benchmark BM_X_Simd/AVX2 BM_X_Scalar 2.0\n"
                                    "fake_benchmark BM_X_Simd/AVX3 BM_X_Scalar 50.0\n")
        self.assertEqual(code, 0, err)
        self.assertIn("skipped  BM_X_Simd/AVX3", out)

    def test_bad_tables_and_binaries_get_clear_errors(self):
        code, _, err = self.guard("fake_benchmark BM_X_Simd/AVX2 BM_X_Scalar\n")
        self.assertEqual(code, 2)
        self.assertIn("expected 4 fields", err)
        code, _, err = self.guard("fake_benchmark BM_X_Simd/AVX2 BM_X_Scalar fast\n")
        self.assertEqual(code, 2)
        self.assertIn("floor 'fast' is not a number", err)
        code, _, err = self.guard("missing_benchmark BM_X_Simd/AVX2 BM_X_Scalar 2\n")
        self.assertEqual(code, 2)
        self.assertIn("missing_benchmark: no such benchmark binary", err)
        code, _, err = self.guard("fake_benchmark BM_Y_Simd/AVX2 BM_Y_Scalar 2\n")
        self.assertEqual(code, 2)
        self.assertIn("no row of the table ran", err)


if __name__ == "__main__":
    unittest.main()
