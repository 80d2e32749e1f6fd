// Exact (bit-for-bit) equality of periodic matrices and models, for the model-file tests.
#pragma once

#include <gtest/gtest.h>

#include "floquet/model_file.hpp"
#include "floquet/periodic_matrix.hpp"

namespace floquet::testing {

inline void expect_same(const PeriodicMatrix& a, const PeriodicMatrix& b) {
  ASSERT_EQ(a.form(), b.form());
  EXPECT_EQ(a.period(), b.period());
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.cols(), b.cols());
  if (a.form() == PeriodicMatrix::Form::sampled) {
    ASSERT_EQ(a.samples().size(), b.samples().size());
    EXPECT_EQ(a.interpolation(), b.interpolation());
    for (std::size_t j = 0; j < a.samples().size(); ++j)
      EXPECT_EQ(a.samples()[j], b.samples()[j]);
    return;
  }
  EXPECT_EQ(a.constant_term(), b.constant_term());
  ASSERT_EQ(a.harmonics().size(), b.harmonics().size());
  for (std::size_t k = 0; k < a.harmonics().size(); ++k) {
    EXPECT_EQ(a.harmonics()[k].order, b.harmonics()[k].order);
    EXPECT_EQ(a.harmonics()[k].cos, b.harmonics()[k].cos);
    EXPECT_EQ(a.harmonics()[k].sin, b.harmonics()[k].sin);
  }
}

inline void expect_same(const Model& a, const Model& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.period, b.period);
  EXPECT_EQ(a.omega, b.omega);
  EXPECT_EQ(a.states, b.states);
  EXPECT_EQ(a.inputs, b.inputs);
  EXPECT_EQ(a.outputs, b.outputs);
  expect_same(a.A, b.A);
  ASSERT_EQ(a.B.has_value(), b.B.has_value());
  if (a.B) expect_same(*a.B, *b.B);
  ASSERT_EQ(a.C.has_value(), b.C.has_value());
  if (a.C) expect_same(*a.C, *b.C);
  ASSERT_EQ(a.cost.has_value(), b.cost.has_value());
  if (!a.cost) return;
  expect_same(a.cost->Q, b.cost->Q);
  ASSERT_EQ(a.cost->R.has_value(), b.cost->R.has_value());
  if (a.cost->R) expect_same(*a.cost->R, *b.cost->R);
}

}  // namespace floquet::testing
