#!/usr/bin/env python3
"""Tests of the observations' predicates, the trusted verdict and the diagnosis on made-up
observations (tools/workbook/observations.py, diagnosis.py); run by ctest (tools.diagnosis).
The predicates are checked against the C++ helpers' rules as compare.cpp states them; `verify`
proves the two agree on every real test."""
import math
import sys
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
from workbook import diagnosis, observations  # noqa: E402
from workbook.observations import Observation  # noqa: E402


def obs(check, expected, got, predicate="rel", tol=1e-12, floor=1.0, passed=None, n=1,
        relation=False, rows=None, test="Force.T", hint="a hint"):
    expected, got = list(expected), list(got)
    if passed is None:
        passed = observations.satisfies(predicate, expected, rows or len(expected), got,
                                        rows or len(got), tol, floor)
    return Observation(test, check, n, predicate, expected, rows or len(expected), got,
                       rows or len(got), tol, floor, hint, passed, relation)


class Predicates(unittest.TestCase):
    def test_relative_uses_the_floor(self):
        self.assertTrue(observations.satisfies("rel", [0.0], 1, [5e-13], 1, 1e-12, 1.0))
        self.assertFalse(observations.satisfies("rel", [0.0], 1, [5e-13], 1, 1e-12, 0.1))

    def test_matrix_scales_by_the_largest_expected_entry(self):
        self.assertTrue(observations.satisfies("matrix", [100.0, 1.0], 2, [100.0, 1 + 5e-11], 2,
                                               1e-12, 0))
        self.assertFalse(observations.satisfies("matrix", [1.0, 1.0], 2, [1.0, 1.0], 1, 1e-12, 0))

    def test_nan_never_passes(self):
        for p in ("abs", "rel", "matrix"):
            self.assertFalse(observations.satisfies(p, [1.0], 1, [math.nan], 1, 1e9, 1.0))


class Bounds(unittest.TestCase):
    """compare.h's bounded / ordered / each_step: got <order> expected, entry by entry, with a
    relative slack toward passing."""

    def test_each_order_as_written(self):
        sat = observations.satisfies
        self.assertTrue(sat("<", [1.0], 1, [0.5], 1, 0.0, 0))
        self.assertFalse(sat("<", [1.0], 1, [1.0], 1, 0.0, 0))
        self.assertTrue(sat("<=", [1.0], 1, [1.0], 1, 0.0, 0))
        self.assertFalse(sat(">", [1.0], 1, [1.0], 1, 0.0, 0))
        self.assertTrue(sat(">=", [1.0], 1, [1.0], 1, 0.0, 0))
        self.assertTrue(sat(">", [1e6], 1, [2e6], 1, 0.0, 0))

    def test_the_slack_is_relative_and_toward_passing(self):
        sat = observations.satisfies
        self.assertTrue(sat("<=", [2.0], 1, [2.0 + 1e-9], 1, 1e-9, 0))
        self.assertFalse(sat("<=", [2.0], 1, [2.0 + 1e-8], 1, 1e-9, 0))
        self.assertTrue(sat(">=", [-2.0], 1, [-2.0 - 1e-9], 1, 1e-9, 0))

    def test_a_series_every_entry_and_its_length(self):
        sat = observations.satisfies
        self.assertTrue(sat("<", [3.0, 2.0, 1.0], 3, [2.0, 1.0, 0.5], 3, 0.0, 0))
        self.assertFalse(sat("<", [3.0, 2.0, 1.0], 3, [2.0, 2.5, 0.5], 3, 0.0, 0))
        self.assertFalse(sat("<", [3.0, 2.0], 2, [2.0], 1, 0.0, 0))

    def test_nan_fails_every_order(self):
        for p in observations.ORDERS:
            self.assertFalse(observations.satisfies(p, [1.0], 1, [math.nan], 1, 1.0, 0))
            self.assertFalse(observations.satisfies(p, [math.nan], 1, [1.0], 1, 1.0, 0))

    def test_a_bound_is_judged_against_the_trusted_runs_bound(self):
        trusted = [obs("error at dt = 1/800", [1e-2], [1e-4], predicate="<", tol=0.0)]
        # A graded run withholds the bound: the student's record carries none, or a wrong one.
        self.assertTrue(observations.verdict(trusted, [obs("error at dt = 1/800", [], [1e-3],
                                                           predicate="<", tol=0.0)])[0])
        ok, why = observations.verdict(trusted, [obs("error at dt = 1/800", [1.0], [0.5],
                                                     predicate="<", tol=0.0)])
        self.assertFalse(ok)
        self.assertIn("expected below 0.01", why)

    def test_a_series_against_itself_is_a_relation(self):
        trusted = [obs("E at every step", [3.0, 2.0], [2.0, 1.0], predicate="<", tol=0.0,
                       relation=True)]
        self.assertTrue(observations.verdict(trusted, [obs("E at every step", [5.0, 4.0],
                                                           [4.0, 3.0], predicate="<", tol=0.0,
                                                           relation=True)])[0])
        ok, why = observations.verdict(trusted, [obs("E at every step", [5.0, 4.0], [4.0, 4.5],
                                                     predicate="<", tol=0.0, relation=True)])
        self.assertFalse(ok)
        self.assertIn("not below", why)

    def test_a_withheld_bound_is_described_from_the_record(self):
        trusted = [obs("relative error", [1e-2], [1e-4], predicate="<", tol=0.0, hint="")]
        observed = observations.with_trusted_expectations(
            [obs("relative error", [], [0.5], predicate="<", tol=0.0)], trusted)
        text = observations.graded_message("relative error: expected (withheld), got 0.5",
                                           trusted, observed)
        self.assertEqual(text, "relative error: expected below 0.01, got 0.5")

    def test_a_mistakes_series_is_matched_to_rounding(self):
        t = obs("E at every step", [3.0], [2.0], predicate="<=", tol=1e-9, relation=True)
        sig = obs("E at every step", [3.0], [4.0], predicate="<=", passed=False)
        self.assertTrue(observations.matches(t, obs("E at every step", [3.0], [4.0 + 1e-12],
                                                    predicate="<="), sig))
        self.assertFalse(observations.matches(t, obs("E at every step", [3.0], [4.1],
                                                     predicate="<="), sig))


class Verdict(unittest.TestCase):
    trusted = [obs("f(q = 2)", [-6.0], [-6.0])]

    def test_right_numbers_pass(self):
        self.assertEqual(observations.verdict(self.trusted, [obs("f(q = 2)", [], [-6.0])])[0], True)

    def test_wrong_or_missing_numbers_fail(self):
        ok, why = observations.verdict(self.trusted, [obs("f(q = 2)", [], [6.0])])
        self.assertFalse(ok)
        self.assertIn("expected -6", why)
        self.assertFalse(observations.verdict(self.trusted, [])[0])

    def test_a_relation_compares_the_students_two_sides(self):
        trusted = [obs("V(-q) against V(q)", [1.0], [1.0], relation=True)]
        self.assertTrue(observations.verdict(trusted, [obs("V(-q) against V(q)", [2.0], [2.0],
                                                           relation=True)])[0])
        self.assertFalse(observations.verdict(trusted, [obs("V(-q) against V(q)", [2.0], [3.0],
                                                            relation=True)])[0])

    def test_a_check_recorded_twice_is_tampering(self):
        line = ('{"test": "A.B", "check": "x", "n": 1, "predicate": "abs", "rows": 1, '
                '"expected": [], "expected_rows": 1, "got": [1], "tol": 0, "floor": 0, '
                '"hint": "", "passed": true}\n')
        with self.assertRaises(observations.Tampered):
            observations.parse(line + line)
        with self.assertRaises(observations.Tampered):
            observations.parse("not json\n")

    def test_a_graded_message_is_built_from_the_records_not_the_text(self):
        # The process's wording does not matter (rewording compare.cpp breaks nothing): the
        # line comes from the trusted record's label, expected value and tolerance.
        message = "whatever the test printed: (withheld)"
        observed = observations.with_trusted_expectations([obs("f(q = 2)", [], [6.0])],
                                                          self.trusted)
        fixed = observations.graded_message(message, self.trusted, observed)
        self.assertEqual(fixed, "f(q = 2): expected -6 (tolerance 1e-12, relative), got 6\n"
                                "  hint: a hint")
        self.assertEqual(observations.graded_message("an exception", self.trusted, [
            obs("f(q = 2)", [-6.0], [-6.0])]), "an exception")

    def test_a_matrix_names_its_first_failing_entry(self):
        o = obs("K", [1.0, 2.0, 3.0, 4.0], [1.0, 2.0, 3.5, 4.0], "matrix", rows=2)
        self.assertEqual(observations.describe(o),
                         "K, entry (0, 1): expected 3 (tolerance 1e-12), got 3.5")


class Diagnosis(unittest.TestCase):
    def mistake(self, name, got):
        return diagnosis.Mistake(f"force.{name}", "force", f"the {name} mistake",
                                 {"Force.T": [obs("f(q = 2)", [-6.0], [got])]})

    def test_the_matching_mistake_is_named_and_only_it(self):
        mistakes = [self.mistake("wrong_sign", 6.0), self.mistake("twice", -12.0)]
        student = {"Force.T": [obs("f(q = 2)", [-6.0], [6.0])]}
        found = diagnosis.diagnose("force", {"Force.T"}, student, mistakes, {"force": {"Force.T"}})
        self.assertEqual([m.name for m in found], ["force.wrong_sign"])

    def test_a_signature_keeps_no_passing_value_and_no_expected_value(self):
        m = diagnosis.Mistake("force.x", "force", "d", {"Force.T": [
            obs("a", [-6.0], [-6.0]), obs("b", [-6.0], [6.0])]})
        saved = m.to_json()["tests"]["Force.T"]
        self.assertEqual(saved[0], {"check": "a", "n": 1, "passed": True})
        self.assertNotIn("expected", saved[1])
        back = diagnosis.Mistake.from_json(m.to_json())
        self.assertTrue(diagnosis.same_numbers(m.tests["Force.T"], back.tests["Force.T"]))

    def test_unknown_mistakes_get_facts_and_keep_the_hint(self):
        # No catalogued mistake matches: nothing contradicts the test's hint, so it stays
        # (for v0 * w written for v0 / w the hint is the fix), and no "matches none" line.
        mistakes = [self.mistake("wrong_sign", 6.0)]
        student = {"Force.T": [obs("f(q = 2)", [-6.0], [-12.0])]}
        notes = diagnosis.feedback("force", {"Force.T"}, student, mistakes, {"force": {"Force.T"}})
        note = notes["Force.T"]
        self.assertEqual(note.mistakes, [])
        self.assertIn("got = 2 x expected", note.lines[0])
        self.assertIsNone(note.drop_hint)
        text = diagnosis.annotate("f(q = 2): expected -6, got -12\n  hint: a hint", note)
        self.assertIn("hint: a hint", text)
        self.assertNotIn("catalogued", text)

    def test_a_hint_is_dropped_only_when_the_numbers_contradict_it(self):
        # The hint of check "a" is about the mistake that fails "a"; the student matches the
        # other mistake, which passes "a" and fails "b": the hint of "a" is contradicted.
        about_a = diagnosis.Mistake("force.a", "force", "fails a", {"Force.T": [
            obs("a", [-6.0], [6.0]), obs("b", [1.0], [1.0])]})
        about_b = diagnosis.Mistake("force.b", "force", "fails b", {"Force.T": [
            obs("a", [-6.0], [-6.0]), obs("b", [1.0], [3.0])]})
        student = {"Force.T": [obs("a", [-6.0], [-5.0], tol=0.5), obs("b", [1.0], [3.0])]}
        note = diagnosis.feedback("force", {"Force.T"}, student, [about_a, about_b],
                                  {"force": {"Force.T"}})["Force.T"]
        self.assertEqual(note.mistakes, ["force.b"])
        # the first failing check is "b" here (a passes within its tolerance): its hint is
        # about force.b, which matched, so it stays
        self.assertIsNone(note.drop_hint)
        first = obs("a", [-6.0], [-7.0])
        self.assertEqual(diagnosis.contradicted_hint(first, "Force.T", [about_b], [about_a, about_b],
                                                     "force"), "a hint")
        self.assertIsNone(diagnosis.contradicted_hint(first, "Force.T", [about_a],
                                                      [about_a, about_b], "force"))

    def test_facts(self):
        self.assertIn("got = -1 (the sign is flipped) x expected on every entry",
                      diagnosis.facts(obs("v", [1.0, 2.0, -3.0], [-1.0, -2.0, 3.0], "matrix")))
        z_only = diagnosis.facts(obs("x", [1, 2, 3, 4, 5, 6], [1, 2, 9, 4, 5, 7], "matrix"))
        self.assertIn("only the z components differ", "; ".join(z_only))
        self.assertIn("the first non-finite value is entry 1 of 3",
                      diagnosis.facts(obs("s", [1, 2, 3], [1, math.inf, math.nan], "matrix"))[0])


if __name__ == "__main__":
    unittest.main(verbosity=2)
