#!/usr/bin/env python3
"""check_file_local_names.py on small files written for each case: what a library's batched
files may and may not define twice (--internal-only), and the test files' rule beside it."""
import pathlib
import subprocess
import sys
import tempfile
import unittest

sys.dont_write_bytecode = True
CHECK = pathlib.Path(__file__).resolve().parent / "check_file_local_names.py"


def run_check(files, *options):
    """(exit code, what it printed) for the given {name: text} files."""
    with tempfile.TemporaryDirectory() as folder:
        paths = []
        for name, text in files.items():
            path = pathlib.Path(folder) / name
            path.write_text(text)
            paths.append(str(path))
        done = subprocess.run([sys.executable, str(CHECK), *options, *paths], capture_output=True, text=True)
        return done.returncode, done.stdout.replace(folder + "/", "")


class InternalOnly(unittest.TestCase):
    def test_a_helper_two_files_keep_to_themselves_is_named_with_both_places(self):
        code, out = run_check(
            {
                "a.cpp": "namespace gp::views {\nnamespace {\n\nint plot_rects(int n) { return n; }\n}\n}\n",
                "b.cpp": "namespace gp::views {\nnamespace {\nint plot_rects(int n, int m) { return n + m; }\n}\n}\n",
            },
            "--internal-only",
        )
        self.assertEqual(code, 1)
        self.assertEqual(out, "b.cpp:3: 'gp::views::plot_rects' is also defined in a.cpp:4\n")

    def test_a_static_function_and_a_constant_count_as_the_files_own(self):
        code, out = run_check(
            {
                "a.cpp": "namespace gp {\nstatic void centre_next() {}\n}\n",
                "b.cpp": "namespace gp {\nstatic void centre_next() {}\n}\n",
                "c.cpp": "namespace gp {\nnamespace {\nconstexpr double kTwoPi = 6.28;\n}\n}\n",
                "d.cpp": "namespace gp {\nnamespace {\nconstexpr double kTwoPi = 6.28;\n}\n}\n",
            },
            "--internal-only",
        )
        self.assertEqual(code, 1)
        self.assertIn("b.cpp:2: 'gp::centre_next' is also defined in a.cpp:2", out)
        self.assertIn("d.cpp:3: 'gp::kTwoPi' is also defined in c.cpp:3", out)

    def test_the_same_name_in_two_named_namespaces_is_two_names(self):
        code, out = run_check(
            {
                "atmosphere.cpp": "namespace gp {\nnamespace {\ndouble layer_pressure(double h) { return h; }\n}\n}\n",
                "air.cpp": "namespace gp::air {\nnamespace {\ndouble layer_pressure(double h) { return h; }\n}\n}\n",
            },
            "--internal-only",
        )
        self.assertEqual((code, out), (0, ""))

    def test_what_a_library_shares_and_what_it_brings_in_are_not_compared(self):
        code, out = run_check(
            {
                "number.cpp": "namespace gp::detail {\nstd::string got(int f) { return {}; }\n}\n",
                "reader.cpp": "namespace gp {\nnamespace {\nusing detail::got;\n}\n}\n",
                "one.cpp": "namespace gp {\nvoid read_instruments(int a) {}\n}\n",
                "two.cpp": "namespace gp {\nvoid read_instruments(double a) {}\n}\n",
            },
            "--internal-only",
        )
        self.assertEqual((code, out), (0, ""))

    def test_a_macro_left_defined_counts(self):
        code, out = run_check({"a.cpp": "#define STEP 1\n", "b.cpp": "#define STEP 2\n"}, "--internal-only")
        self.assertEqual(code, 1)
        self.assertEqual(out, "b.cpp:1: 'macro STEP' is also defined in a.cpp:1\n")


class TestFiles(unittest.TestCase):
    def test_every_namespace_scope_name_of_two_test_files_is_compared(self):
        code, out = run_check(
            {
                "a_test.cpp": "namespace gp {\nvoid hold() {}\n}\n",
                "b_test.cpp": "namespace other {\nvoid hold() {}\n}\n",
            }
        )
        self.assertEqual(code, 1)
        self.assertEqual(out, "b_test.cpp:2: 'hold' is also defined in a_test.cpp:2\n")


if __name__ == "__main__":
    unittest.main()
