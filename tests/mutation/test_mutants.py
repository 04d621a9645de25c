"""Unit tests of the mutant generator on small C++ snippets whose mutants are known by hand."""
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mutants  # noqa: E402
import mutate  # noqa: E402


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


    def test_a_field_is_replaced_by_a_sibling_of_its_type_and_struct(self):
        params = ("struct P {\n  Scalar speed_bandwidth = Scalar(1);\n"
                  "  Scalar turn_bandwidth = Scalar(2);\n  bool flag = false;\n"
                  "  int count = 3;\n};\n")
        use = "Scalar f(const P& p) {\n  return p.speed_bandwidth * g(p.count);\n}\n"
        siblings = mutants.sibling_fields([params])
        self.assertEqual(siblings, {"speed_bandwidth": ["turn_bandwidth"],
                                    "turn_bandwidth": ["speed_bandwidth"]})
        found = [m.apply(use) for m in mutants.generate("u.hpp", use, siblings=siblings)
                 if m.operator == "subst-member"]
        self.assertEqual(found, [use.replace("p.speed_bandwidth", "p.turn_bandwidth")])

    def test_a_field_shared_by_two_types_takes_only_siblings_both_have(self):
        a = "struct A {\n  Scalar max_force = 1;\n  Scalar max_torque = 2;\n  Scalar m = 3;\n};\n"
        b = "struct B {\n  Scalar max_force = 1;\n  Scalar max_torque = 2;\n};\n"
        self.assertEqual(mutants.sibling_fields([a, b])["max_force"], ["max_torque"])
        # m is A's alone: its siblings are A's.
        self.assertEqual(mutants.sibling_fields([a, b])["m"], ["max_force", "max_torque"])
        c = "struct C {\n  Scalar max_force = 1;\n  Scalar mass = 2;\n};\n"
        self.assertNotIn("max_force", mutants.sibling_fields([b, c]))  # no sibling in both

    def test_a_bare_member_is_replaced_only_by_one_of_its_own_class(self):
        code = ("class L {\n public:\n  void f() {\n    reached_ = tripped_;\n    h_.g();\n"
                "  }\n private:\n  bool reached_ = false;\n  bool tripped_ = false;\n"
                "  Unwrapper h_;\n};\n")
        found = sorted(m.mutated_line(code) for m in mutants.generate("l.hpp", code)
                       if m.operator == "subst-member")
        self.assertEqual(found, ["reached_ = reached_;", "tripped_ = tripped_;"])

    def test_a_local_read_is_replaced_by_the_nearest_other_local_of_its_type(self):
        code = ("Scalar f(Scalar x) {\n  const Scalar a = x * 2;\n  const int n = 3;\n"
                "  const Scalar b = a + x;\n  return b - a;\n}\n")
        found = sorted(m.mutated_line(code) for m in mutants.generate("f.hpp", code)
                       if m.operator == "subst-local")
        # a's read on b's line: no other Scalar local before it; in the return, b <-> a.
        self.assertEqual(found, ["return a - a;", "return b - b;"])

    def test_fields_of_a_type_are_not_locals(self):
        code = ("struct P {\n  Scalar a = 1;\n  Scalar b = 2;\n  void validate() const {\n"
                "    check(a);\n  }\n};\n")
        self.assertEqual([m for m in mutants.generate("p.hpp", code)
                          if m.operator == "subst-local"], [])

    def test_a_latch_that_forgets_and_a_guard_dropped(self):
        code = ("void f() {\n  reached_ = reached_ || inside;\n"
                "  if (!latched_ && ok) latched_ = g();\n  tripped_ = a ||\n             b;\n}\n")
        found = {m.apply(code) for m in mutants.generate("x.hpp", code)
                 if m.operator == "latch-drop"}
        self.assertEqual(found, {
            code.replace("tripped_ = a ||\n             b;", ""),
            code.replace("reached_ || inside", "inside"),
            code.replace("!latched_ && ok", "ok")})


class ScoreTest(unittest.TestCase):
    def test_substitution_operators_are_scored_apart_and_with_the_others(self):
        results = [("subst-member", "killed"), ("subst-member", "survived"),
                   ("latch-drop", "timeout"), ("subst-local", "equivalent"),
                   ("arith", "killed"), ("arith", "killed"), ("const", "survived"),
                   ("drop-stmt", "not-compiling")]
        self.assertEqual(mutate.score_lines(results), [
            "  all operators: 66.7% (4 / 6)",
            "  substitution (subst-member, subst-local, latch-drop): 66.7% (2 / 3)",
            "  the others: 66.7% (2 / 3)"])
        only_arith = [("arith", "killed"), ("arith", "survived"), ("arith", "survived")]
        self.assertEqual(mutate.score_lines(only_arith), [
            "  all operators: 33.3% (1 / 3)",
            "  substitution (subst-member, subst-local, latch-drop): 100.0% (0 / 0)",
            "  the others: 33.3% (1 / 3)"])


class CarryOverTest(unittest.TestCase):
    def setUp(self):
        code = "int a = 1;\nint b = 2;\n"
        self.mutants = [m for m in mutants.generate("x.hpp", code) if m.operator == "const"]
        self.assertEqual(len(self.mutants), 2)
        first, second = self.mutants
        self.earlier = {first.ident: {"status": "survived"}, second.ident: {"status": "killed"},
                        "x.hpp:0000000000:0:const:0:1": {"status": "killed"}}

    def test_rerun_runs_the_survivors_again_and_carries_the_rest(self):
        run, carried, gone = mutate.carry_over(self.earlier, self.mutants, keep_survivors=False)
        self.assertEqual([m.ident for m in run], [self.mutants[0].ident])
        self.assertEqual([(m.ident, r["status"]) for m, r in carried],
                         [(self.mutants[1].ident, "killed")])
        self.assertEqual(gone, ["x.hpp:0000000000:0:const:0:1"])

    def test_resume_carries_the_survivors_too(self):
        run, carried, _ = mutate.carry_over(self.earlier, self.mutants, keep_survivors=True)
        self.assertEqual(run, [])
        self.assertEqual(sorted(r["status"] for _, r in carried), ["killed", "survived"])

    def test_a_changed_line_is_run_again(self):
        changed = [m for m in mutants.generate("x.hpp", "int a = 1;\nint b = 3;\n")
                   if m.operator == "const"]
        run, carried, gone = mutate.carry_over(self.earlier, changed, keep_survivors=True)
        self.assertEqual([m.ident for m in run], [changed[1].ident])
        self.assertEqual(len(carried), 1)
        self.assertIn(self.mutants[1].ident, gone)


class CoverageTest(unittest.TestCase):
    coverage = {"a": {"h.hpp": {10: 3, 11: 0, 12: 1}},
                "b": {"h.hpp": {10: 0, 11: 0}, "g.hpp": {5: 2}},
                "c": {}}

    def test_a_mutant_runs_on_the_units_that_execute_one_of_its_lines(self):
        self.assertEqual(mutate.covering_units(self.coverage, "h.hpp", [10]), {"a"})
        self.assertEqual(mutate.covering_units(self.coverage, "h.hpp", [11, 12]), {"a"})
        self.assertEqual(mutate.covering_units(self.coverage, "g.hpp", [5]), {"b"})

    def test_a_line_executed_by_none_is_run_on_the_units_with_code_for_it(self):
        # run in none of them, or in a child process that aborted before writing its counts
        self.assertEqual(mutate.covering_units(self.coverage, "h.hpp", [11]), {"a", "b"})

    def test_a_line_no_unit_has_code_for_is_run_on_every_unit(self):
        self.assertIsNone(mutate.covering_units(self.coverage, "h.hpp", [20]))
        self.assertIsNone(mutate.covering_units(self.coverage, "other.hpp", [10]))

    def test_gcov_documents_are_read_for_the_library_headers_alone(self):
        root = "/repo"
        document = {"current_working_directory": "/repo/build/tests", "files": [
            {"file": "/repo/include/unicycle_control/x.hpp",
             "lines": [{"line_number": 3, "count": 2}, {"line_number": 4, "count": 0}]},
            {"file": "../../include/unicycle_control/detail/y.hpp",
             "lines": [{"line_number": 7, "count": 1}, {"line_number": 7, "count": 5}]},
            {"file": "/usr/include/c++/12/cmath", "lines": [{"line_number": 1, "count": 9}]},
            {"file": "/repo/tests/test_x.cpp", "lines": [{"line_number": 1, "count": 9}]}]}
        self.assertEqual(mutate.parse_gcov_json(document, root), {
            "include/unicycle_control/x.hpp": {3: 2, 4: 0},
            "include/unicycle_control/detail/y.hpp": {7: 6}})


if __name__ == "__main__":
    unittest.main()
