#include <gtest/gtest.h>

#include <cmath>

#include "subdivision/quadrature.hpp"

using namespace activesurf;

namespace {
double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }
// Exact integral of s1^i s2^j over the reference triangle.
double exact_monomial(int i, int j) { return factorial(i) * factorial(j) / factorial(i + j + 2); }
double rule_monomial(const QuadratureRule& r, int i, int j) {
  double sum = 0;
  for (int q = 0; q < r.size(); ++q) sum += r.weights[q] * std::pow(r.points[q][0], i) * std::pow(r.points[q][1], j);
  return 0.5 * sum;
}
}  // namespace

class QuadratureRuleTest : public ::testing::TestWithParam<int> {};

TEST_P(QuadratureRuleTest, IntegratesMonomialsUpToItsDegreeExactly) {
  const QuadratureRule r = triangle_rule(GetParam());
  ASSERT_EQ(r.size(), GetParam());
  for (int d = 0; d <= r.degree; ++d)
    for (int i = 0; i <= d; ++i)
      EXPECT_NEAR(rule_monomial(r, i, d - i), exact_monomial(i, d - i), 2e-15)
          << "degree " << d << " monomial s1^" << i << " s2^" << d - i;
}

TEST_P(QuadratureRuleTest, DegreeIsSharp) {
  const QuadratureRule r = triangle_rule(GetParam());
  const int d = r.degree + 1;
  double worst = 0;
  for (int i = 0; i <= d; ++i) worst = std::max(worst, std::abs(rule_monomial(r, i, d - i) - exact_monomial(i, d - i)));
  EXPECT_GT(worst, 1e-8);
}

TEST_P(QuadratureRuleTest, PointsLieInsideAndWeightsArePositive) {
  const QuadratureRule r = triangle_rule(GetParam());
  for (int q = 0; q < r.size(); ++q) {
    EXPECT_GT(r.points[q][0], 0);
    EXPECT_GT(r.points[q][1], 0);
    EXPECT_LT(r.points[q].sum(), 1);
    EXPECT_GT(r.weights[q], 0);
  }
}

INSTANTIATE_TEST_SUITE_P(AllRules, QuadratureRuleTest, ::testing::Values(1, 3, 6, 7, 12));

TEST(QuadratureRule, UnknownSizeIsRejectedWithTheAvailableList) {
  try {
    triangle_rule(5);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("available: 1, 3, 6, 7, 12"), std::string::npos);
  }
}

TEST(SubdividedRule, KeepsTheDegreeAndConvergesAtTheCompositeRateOnASmoothIntegrand) {
  const QuadratureRule base = triangle_rule(3);  // degree 2
  for (int levels : {1, 2}) {
    const QuadratureRule r = subdivided_rule(base, levels);
    ASSERT_EQ(r.size(), 3 << (2 * levels));
    for (int d = 0; d <= 2; ++d)
      for (int i = 0; i <= d; ++i) EXPECT_NEAR(rule_monomial(r, i, d - i), exact_monomial(i, d - i), 2e-15);
    for (int q = 0; q < r.size(); ++q) {
      EXPECT_GT(r.points[q].minCoeff(), 0);
      EXPECT_LT(r.points[q].sum(), 1);
    }
  }
  // exp(s1 + 2 s2): the composite of the symmetric degree-2 rule converges as h^4 (its
  // odd-order error terms cancel by symmetry; error ratio 16 per level).
  auto integrate = [](const QuadratureRule& r) {
    double sum = 0;
    for (int q = 0; q < r.size(); ++q) sum += 0.5 * r.weights[q] * std::exp(r.points[q][0] + 2 * r.points[q][1]);
    return sum;
  };
  const double exact = (std::exp(2.0) - 1) / 2 - (std::exp(1.0) - 1);  // int_T e^(s1 + 2 s2)
  const double e1 = std::abs(integrate(subdivided_rule(base, 1)) - exact);
  const double e2 = std::abs(integrate(subdivided_rule(base, 2)) - exact);
  const double e3 = std::abs(integrate(subdivided_rule(base, 3)) - exact);
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.2);
  EXPECT_NEAR(std::log2(e2 / e3), 4.0, 0.2);
  EXPECT_EQ(subdivided_rule(base, 0).size(), 3);
  EXPECT_THROW(subdivided_rule(base, -1), std::invalid_argument);
}
