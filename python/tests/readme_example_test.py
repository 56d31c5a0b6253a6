"""Runs the Python examples of the repository's README.md, exactly as printed.

An example is the ```python block after a `<!-- python-example... -->` marker.
Each asserts its own results (the first: solved, checked by the scalar
checker, MV and FFC agree; the robots example: a valid state and motion of a
Panda + UR5 team), so running it is the test.
"""

import os
import re
import sys
import unittest


def readme_examples():
    """{marker: code} of every ```python block after a `<!-- python-example... -->` marker."""
    path = os.path.join(os.environ["TEST_SRCDIR"], os.environ["TEST_WORKSPACE"], "README.md")
    with open(path) as f:
        text = f.read()
    return dict(re.findall(r"<!-- (python-example[a-z-]*) -->\n```python\n(.*?)```", text,
                           re.DOTALL))


class ReadmeExampleTest(unittest.TestCase):
    def setUp(self):
        self.examples = readme_examples()

    def run_example(self, marker):
        self.assertIn(marker, self.examples, f"README.md has no ```python block after "
                                             f"<!-- {marker} -->")
        code = self.examples[marker]
        exec(compile(code, f"README.md {marker}", "exec"), {"__name__": "__readme__"})
        return code

    def test_the_example_runs(self):
        code = self.run_example("python-example")
        self.assertIn("vamrmp.plan(", code)
        self.assertLessEqual(len([l for l in code.splitlines() if l.strip()]), 10)

    def test_the_robots_example_runs(self):
        code = self.run_example("python-example-robots")
        self.assertIn("vamrmp.load_robot(", code)
        self.assertIn("path_set(", code)


if __name__ == "__main__":
    sys.exit(unittest.main())
