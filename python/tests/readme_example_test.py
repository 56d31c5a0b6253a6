"""Runs the Python example of the repository's README.md, exactly as printed.

The example is the ```python block after the `<!-- python-example -->` marker;
it asserts its own results (solved, checked by the scalar checker, MV and FFC
agree), so running it is the test.
"""

import os
import re
import sys
import unittest


def readme_example():
    path = os.path.join(os.environ["TEST_SRCDIR"], os.environ["TEST_WORKSPACE"], "README.md")
    with open(path) as f:
        text = f.read()
    match = re.search(r"<!-- python-example -->\n```python\n(.*?)```", text, re.DOTALL)
    if match is None:
        raise AssertionError("README.md has no ```python block after <!-- python-example -->")
    return match.group(1)


class ReadmeExampleTest(unittest.TestCase):
    def test_the_example_runs(self):
        code = readme_example()
        self.assertIn("vamrmp.plan(", code)
        self.assertLessEqual(len([l for l in code.splitlines() if l.strip()]), 10)
        exec(compile(code, "README.md example", "exec"), {"__name__": "__readme__"})


if __name__ == "__main__":
    sys.exit(unittest.main())
