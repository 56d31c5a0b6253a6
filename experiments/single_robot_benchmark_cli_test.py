"""The single_robot_benchmark binary's flags: each malformed value is refused
before anything is planned, with exit code 2 and a message that names the
flag and the value (a time limit the planner rejects used to run every
query and print a table of unsolved ones)."""

import os
import subprocess
import unittest

BINARY = os.path.join(os.environ.get("TEST_SRCDIR", ""), os.environ.get("TEST_WORKSPACE", ""),
                      "experiments", "single_robot_benchmark")

# (flag, what the message must contain)
BAD = [
    ("--time_limit=nan", "--time_limit: time limit must be positive, got nan"),
    ("--time_limit=-1", "--time_limit: time limit must be positive, got -1"),
    ("--time_limit=0", "--time_limit: time limit must be positive, got 0"),
    ("--ranges=abc", "--ranges: 'abc' is not a number"),
    ("--ranges=2,-1", "--ranges: range must be positive, got -1"),
    ("--ranges=nan", "--ranges: range must be positive, got nan"),
    ("--queries=-1", "--queries=-1 is negative"),
    ("--max_problems=-2", "--max_problems=-2 is negative"),
    ("--coarse_motion_resolution=-5", "--coarse_motion_resolution:"),
    ("--backends=", "--backends is empty"),
]


class SingleRobotBenchmarkCliTest(unittest.TestCase):
    def test_malformed_flags_are_refused_naming_the_value(self):
        for flag, message in BAD:
            with self.subTest(flag=flag):
                p = subprocess.run([BINARY, flag], capture_output=True, text=True, timeout=60)
                self.assertEqual(p.returncode, 2, p.stderr)
                self.assertIn(message, p.stderr)
                # Refused before planning: no progress line, no table.
                self.assertNotIn("problems x", p.stderr)
                self.assertEqual(p.stdout, "")


if __name__ == "__main__":
    unittest.main()
