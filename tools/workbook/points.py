"""A chapter's points, one rule for `check`/`status` and for `grade`: a passed test earns its
points; the tests of an optional exercise are a bonus, outside the maximum (Gradescope adds
their score as extra credit)."""


class ChapterPoints:
    """Mixed into a chapter's result, which has `chapter` (common.Chapter), `tests` (the graded
    runner.TestCase list) and `outcomes` (runner.Outcome list)."""

    def is_bonus(self, test):
        """A test of an optional exercise: its points are extra credit, above the maximum."""
        return any(e.optional and e.name == test.exercise for e in self.chapter.exercises)

    @property
    def max_points(self):
        """The chapter's maximum: the points of its required exercises."""
        return sum(t.points for t in self.tests if not self.is_bonus(t))

    @property
    def bonus_max_points(self):
        return sum(t.points for t in self.tests if self.is_bonus(t))

    @property
    def points(self):
        """Every passed test's points, bonus included (so at most max + bonus_max)."""
        return sum(o.test.points for o in self.outcomes if o.passed)

    @property
    def bonus_points(self):
        return sum(o.test.points for o in self.outcomes if o.passed and self.is_bonus(o.test))
