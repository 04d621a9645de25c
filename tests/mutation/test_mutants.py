"""Unit tests of the mutant generator on small C++ snippets whose mutants are known by hand."""
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mutants  # noqa: E402


def mutated(code, operator):
    return sorted(m.apply(code) for m in mutants.generate("x.hpp", code) if m.operator == operator)


class GeneratorTest(unittest.TestCase):
    def test_binary_operators_are_swapped_and_template_brackets_left_alone(self):
        code = "auto f(const Matrix<S, 2, 1>& a) { return a[0] * b + c; }\n"
        self.assertEqual(mutated(code, "arith"), [
            "auto f(const Matrix<S, 2, 1>& a) { return a[0] * b - c; }\n",
            "auto f(const Matrix<S, 2, 1>& a) { return a[0] / b + c; }\n"])
        self.assertEqual(mutated(code, "ror-boundary"), [])

    def test_comparisons_get_boundary_and_negated_mutants(self):
        code = "bool g = x >= y;\n"
        self.assertEqual(mutated(code, "ror-boundary"), ["bool g = x > y;\n"])
        self.assertEqual(mutated(code, "ror-negate"), ["bool g = x < y;\n"])

    def test_comments_strings_and_preprocessor_lines_are_not_mutated(self):
        code = ('#define A 1 + 2\n'
                'int f() { return g("a - b", 3); }  // 4 * 5\n'
                '/* 6 - 7 */\n')
        found = [m.apply(code) for m in mutants.generate("x.hpp", code)]
        self.assertEqual(sorted(found), [code.replace("3)", "4)")])

    def test_unary_minus_is_dropped_but_not_binary_minus_or_arrow(self):
        code = "x = f(-a, b - c, p->q);\n"
        self.assertEqual(mutated(code, "sign-drop"), ["x = f(a, b - c, p->q);\n"])

    def test_terms_and_factors_are_dropped_to_the_end_of_the_term(self):
        code = "return u(-k1 * x[0] - k2 * f(y, z) + k3 * t, 1);\n"
        self.assertEqual(mutated(code, "drop-term"), [
            "return u(-k1 * x[0] + k3 * t, 1);\n",
            "return u(-k1 * x[0] - k2 * f(y, z), 1);\n"])
        self.assertIn("return u(-k1 - k2 * f(y, z) + k3 * t, 1);\n", mutated(code, "drop-factor"))

    def test_simple_adjacent_arguments_are_swapped(self):
        code = "y = h(a.b, c[1], -d);\n"
        self.assertEqual(mutated(code, "swap-args"),
                         ["y = h(a.b, -d, c[1]);\n", "y = h(c[1], a.b, -d);\n"])

    def test_constants_booleans_and_statements(self):
        code = "void f() {\n  count_ = 0.5;\n  ok = true;\n  log.clear();\n}\n"
        self.assertIn("void f() {\n  count_ = 1.0;\n  ok = true;\n  log.clear();\n}\n",
                      mutated(code, "const"))
        self.assertEqual(mutated(code, "bool"),
                         ["void f() {\n  count_ = 0.5;\n  ok = false;\n  log.clear();\n}\n"])
        self.assertEqual(len(mutated(code, "drop-stmt")), 3)

    def test_template_arguments_are_not_constants(self):
        self.assertEqual(mutated("auto h = s.template head<3>();\n", "const"), [])

    def test_identifiers_are_stable_under_edits_elsewhere(self):
        code = "int a = b + c;\n"
        first = {m.ident for m in mutants.generate("x.hpp", code)}
        shifted = {m.ident for m in mutants.generate("x.hpp", "\n// a comment\n" + code)}
        self.assertEqual(first, shifted)
        self.assertEqual(len(first), len(mutants.generate("x.hpp", code)))


if __name__ == "__main__":
    unittest.main()
