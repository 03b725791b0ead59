// Chapter 7, the reduced coordinates: the selection matrix P (eq. 7.1), the pinned positions b
// (eq. 7.2) and q = P^T q^ + b (eq. 7.3). P is checked against the identity's rows, P P^T = I
// and P^T P = the projector onto the free coordinates; b and q against closed forms, with P
// built in the test so each exercise is graded alone.
#include "compare.h"
#include "graded.h"
#include "pins.h"
#include "pins_in_test.h"
#include "same_answer.h"

#include <string>

using wb::test::matrices_agree;
using wb::test::matrices_near;
using wb::test::near;
using wb::test::same_answer_twice;

namespace {
Eigen::VectorXi pins(std::initializer_list<int> list) {
  Eigen::VectorXi p(static_cast<Eigen::Index>(list.size()));
  Eigen::Index i = 0;
  for (int v : list) p[i++] = v;
  return p;
}
Eigen::VectorXd some_q(int n) {
  Eigen::VectorXd q(3 * n);
  for (int i = 0; i < 3 * n; ++i) q[i] = 0.5 + 1.25 * i - 0.1 * i * i;
  return q;
}
const char* kShapeHint = "P has one ROW per free coordinate and one column per coordinate of q: "
                         "3(n - p) x 3n, so that q^ = P q";

// P's shape 3(n - p) x 3n, then every entry against the identity's rows of the free coordinates
// (selection_in_test). The caller stops when HasFatalFailure() (a wrong shape).
void expect_selection(const Eigen::SparseMatrix<double>& P, int n, const Eigen::VectorXi& pinned,
                      const std::string& pinned_text, const std::string& rows_hint,
                      const std::string& entries_hint) {
  const auto rows = static_cast<int>(3 * (n - pinned.size()));
  const std::string where = "for n = " + std::to_string(n) + ", pinned {" + pinned_text + "} (" +
                            std::to_string(rows) + " x " + std::to_string(3 * n) + ")";
  ASSERT_TRUE(near("rows of P " + where, rows, static_cast<double>(P.rows()), 0, rows_hint));
  ASSERT_TRUE(near("columns of P " + where, 3 * n, static_cast<double>(P.cols()), 0, kShapeHint));
  EXPECT_TRUE(matrices_near("P for n = " + std::to_string(n) + ", pinned vertices {" +
                                pinned_text + "}",
                            Eigen::MatrixXd(wb::test::selection_in_test(n, pinned)),
                            Eigen::MatrixXd(P), 0.0, entries_hint));
}
}  // namespace

WB_TEST(SelectionMatrix, PicksTheFreeCoordinatesInOrder, 2, "selection_matrix") {
  const int n = 5;
  const Eigen::VectorXi pinned = pins({1, 3});
  const Eigen::SparseMatrix<double> P = wb::selection_matrix(n, pinned);
  EXPECT_TRUE(same_answer_twice("P for n = 5, pinned {1, 3}, built twice", Eigen::MatrixXd(P),
                                Eigen::MatrixXd(wb::selection_matrix(n, pinned))));
  expect_selection(P, n, pinned, "1, 3", kShapeHint,
                   "row r of P is the row of the identity of the r-th FREE coordinate "
                   "(vertices 0, 2, 4 here, x, y, z each)");
  if (HasFatalFailure()) return;
  const Eigen::VectorXd q = some_q(n);
  Eigen::VectorXd expected(9);
  expected << q.segment<3>(0), q.segment<3>(6), q.segment<3>(12);
  EXPECT_TRUE(matrices_near("q^ = P q", expected, P * q, 1e-15));
}

WB_TEST(SelectionMatrix, PicksTheFreeCoordinatesWithNeighbouringUnsortedPinsAtBothEnds, 1,
        "selection_matrix") {
  // Vertices 3 and 4 are neighbours, 0 and 7 the first and the last; the list is not sorted.
  const int n = 8;
  const Eigen::VectorXi pinned = pins({7, 3, 0, 4});
  const Eigen::SparseMatrix<double> P = wb::selection_matrix(n, pinned);
  expect_selection(P, n, pinned, "7, 3, 0, 4",
                   std::string(kShapeHint) + "; every pinned vertex removes three rows, two "
                   "neighbouring ones six",
                   "row 3 r + c of P selects coordinate c of the r-th FREE vertex (1, 2, 5, 6 "
                   "here): the row of free vertex i is 3 (i - number of pinned vertices before "
                   "i), counting each of two neighbouring pins, the first vertex's too, and "
                   "whatever order the pin list is in");
}

WB_TEST(SelectionMatrix, TimesItsTransposeIsTheIdentity, 1, "selection_matrix") {
  for (const Eigen::VectorXi& pinned : {pins({0}), pins({2, 5, 6}), pins({})}) {
    const int n = 7;
    const Eigen::SparseMatrix<double> P = wb::selection_matrix(n, pinned);
    const auto free = static_cast<Eigen::Index>(3 * (n - pinned.size()));
    const std::string pinned_text = std::to_string(pinned.size()) + " of 7 vertices pinned";
    ASSERT_TRUE(near("rows of P, " + pinned_text, static_cast<double>(free),
                     static_cast<double>(P.rows()), 0, kShapeHint));
    ASSERT_TRUE(near("columns of P, " + pinned_text, 3.0 * n, static_cast<double>(P.cols()), 0,
                     kShapeHint));
    const std::string name = std::to_string(pinned.size()) + " of 7 vertices pinned";
    EXPECT_TRUE(matrices_near("P P^T, " + name, Eigen::MatrixXd::Identity(free, free),
                              Eigen::MatrixXd(P * P.transpose()), 0.0,
                              "each free coordinate is selected exactly once"));
    Eigen::VectorXd mask = Eigen::VectorXd::Ones(3 * n);
    for (int c : wb::test::coordinates(n, pinned, false)) mask[c] = 0;
    EXPECT_TRUE(matrices_near("P^T P (the projector onto the free coordinates), " + name,
                              Eigen::MatrixXd(mask.asDiagonal()),
                              Eigen::MatrixXd(P.transpose() * P), 0.0,
                              "all three coordinates x, y, z of a pinned vertex are removed"));
  }
}

WB_TEST(SelectionMatrix, DoesNotDependOnTheOrderOfThePins, 1, "selection_matrix") {
  const Eigen::SparseMatrix<double> a = wb::selection_matrix(6, pins({4, 0, 2}));
  const Eigen::SparseMatrix<double> b = wb::selection_matrix(6, pins({0, 2, 4}));
  ASSERT_EQ(a.rows(), 9) << kShapeHint;
  EXPECT_TRUE(matrices_agree("P for pins {4, 0, 2} against P for pins {0, 2, 4}", Eigen::MatrixXd(b),
                            Eigen::MatrixXd(a), 0.0,
                            "go through the vertices in order and skip the pinned ones"));
}

WB_TEST(PinnedPositions, HoldThePinnedCoordinatesAndZerosElsewhere, 2, "pinned_positions") {
  const int n = 6;
  const Eigen::VectorXi pinned = pins({5, 0});
  const Eigen::VectorXd q = some_q(n);
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(3 * n);
  expected.segment<3>(0) = q.segment<3>(0);
  expected.segment<3>(15) = q.segment<3>(15);
  const Eigen::VectorXd b = wb::pinned_positions(q, wb::test::selection_in_test(n, pinned));
  EXPECT_TRUE(same_answer_twice("b for n = 6, pinned {0, 5}, called twice", b,
                                wb::pinned_positions(q, wb::test::selection_in_test(n, pinned))));
  EXPECT_TRUE(matrices_near("b for n = 6, pinned {0, 5}", expected, b, 1e-14,
                            "b = q - P^T P q keeps the PINNED coordinates and is zero at the "
                            "free ones"));
  const Eigen::VectorXd q2 = -2.0 * q;
  Eigen::VectorXd expected2 = Eigen::VectorXd::Zero(3 * n);
  expected2.segment<6>(6) = q2.segment<6>(6);
  wb::test::expect_answers_in_a_row(
      "b", "n = 6, pinned {0, 5}", expected,
      [&] { return wb::pinned_positions(q, wb::test::selection_in_test(n, pinned)); },
      "n = 6, pinned {2, 3}, q times -2", expected2,
      [&] { return wb::pinned_positions(q2, wb::test::selection_in_test(n, pins({2, 3}))); }, 1e-14,
      "b keeps the pinned coordinates of the q it is given");
}

WB_TEST(PinnedPositions, AreInvisibleToTheSelection, 1, "pinned_positions") {
  const int n = 8;
  const Eigen::VectorXi pinned = pins({1, 2, 7});
  const Eigen::SparseMatrix<double> P = wb::test::selection_in_test(n, pinned);
  const Eigen::VectorXd q = some_q(n);
  const Eigen::VectorXd b = wb::pinned_positions(q, P);
  ASSERT_EQ(b.size(), 3 * n) << "b is a full 3n-vector";
  EXPECT_TRUE(matrices_near("P b", Eigen::VectorXd::Zero(P.rows()), P * b, 1e-14,
                            "b must be zero at every free coordinate"));
  EXPECT_TRUE(matrices_agree("P^T P q + b against q", q, P.transpose() * (P * q) + b, 1e-13,
                            "free part plus pinned part is the whole q"));
}

WB_TEST(FullCoordinates, RebuildQFromTheFreeCoordinatesAndB, 2, "full_coordinates") {
  const int n = 7;
  const Eigen::VectorXi pinned = pins({3, 6});
  const Eigen::SparseMatrix<double> P = wb::test::selection_in_test(n, pinned);
  const Eigen::VectorXd q = some_q(n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(3 * n);
  b.segment<3>(9) = q.segment<3>(9);
  b.segment<3>(18) = q.segment<3>(18);
  EXPECT_TRUE(matrices_near("P^T q^ + b with q^ = P q, n = 7, pinned {3, 6}", q,
                            wb::full_coordinates(P * q, P, b), 1e-13,
                            "q = P^T q^ + b: P^T puts the free coordinates back in place, b "
                            "adds the pinned ones"));
}

WB_TEST(FullCoordinates, MoveOnlyTheFreeVertices, 1, "full_coordinates") {
  const int n = 4;
  const Eigen::VectorXi pinned = pins({0});
  const Eigen::SparseMatrix<double> P = wb::test::selection_in_test(n, pinned);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(3 * n);
  b.head<3>() << 1.0, 2.0, 3.0;
  const Eigen::VectorXd q_hat = Eigen::VectorXd::LinSpaced(9, -4.0, 4.0);
  const Eigen::VectorXd q = wb::full_coordinates(q_hat, P, b);
  EXPECT_TRUE(same_answer_twice("q = P^T q^ + b for n = 4, pinned {0}, called twice", q,
                                wb::full_coordinates(q_hat, P, b)));
  Eigen::VectorXd b2 = Eigen::VectorXd::Zero(12);
  b2.segment<3>(6) << -0.5, 4.0, 1.5;  // vertex 2 pinned this time
  const Eigen::SparseMatrix<double> P2 = wb::test::selection_in_test(n, pins({2}));
  Eigen::VectorXd expected2(12);
  expected2 << q_hat.head<6>(), -0.5, 4.0, 1.5, q_hat.tail<3>();
  Eigen::VectorXd expected(12);
  expected << 1.0, 2.0, 3.0, q_hat;
  wb::test::expect_answers_in_a_row(
      "q = P^T q^ + b", "n = 4, pinned {0}", expected,
      [&] { return wb::full_coordinates(q_hat, P, b); }, "n = 4, pinned {2}", expected2,
      [&] { return wb::full_coordinates(q_hat, P2, b2); }, 1e-15,
      "P^T puts the free coordinates back in place, b adds the pinned ones");
  ASSERT_EQ(q.size(), 12) << "q is the full 3n-vector";
  EXPECT_TRUE(matrices_near("the pinned vertex 0 in q", b.head<3>(), q.head<3>(), 1e-15,
                            "a pinned vertex sits at b, whatever q^ is"));
  EXPECT_TRUE(matrices_near("the free vertices 1..3 in q", q_hat, q.tail<9>(), 1e-15,
                            "the free vertices take the values of q^, in order"));
}
