// Gaze angle -> contraction: linear interpolation (thesis eq. 3.10), end-slope
// extrapolation, clamping to the muscle's range.
#include "palpebra/lids/contraction_table.hpp"

#include <gtest/gtest.h>

using namespace palpebra;

namespace {
ContractionTable table() {
  ContractionTable t;
  t.pitch_deg = {-15, 0, 15};
  t.contraction = {-3, 0, 2};
  t.k_min = -5;
  t.k_max = 4;
  return t;
}
}  // namespace

TEST(ContractionTable, ReproducesRowsAndInterpolatesLinearly_eq3_10) {
  const ContractionTable t = table();
  EXPECT_DOUBLE_EQ(contraction_at(t, -15), -3);
  EXPECT_DOUBLE_EQ(contraction_at(t, 0), 0);
  EXPECT_DOUBLE_EQ(contraction_at(t, 15), 2);
  EXPECT_DOUBLE_EQ(contraction_at(t, 7.5), 1);
  EXPECT_DOUBLE_EQ(contraction_at(t, -5), -1);
}

TEST(ContractionTable, ExtrapolatesWithEndSlopesThenClamps) {
  const ContractionTable t = table();
  EXPECT_DOUBLE_EQ(contraction_at(t, 22.5), 3);   // slope 2/15 beyond the last row
  EXPECT_DOUBLE_EQ(contraction_at(t, 60), 4);     // clamped to k_max
  EXPECT_DOUBLE_EQ(contraction_at(t, -20), -4);   // slope 3/15 before the first row
  EXPECT_DOUBLE_EQ(contraction_at(t, -60), -5);   // clamped to k_min
}

TEST(ContractionTable, DegenerateTables) {
  ContractionTable t;
  EXPECT_EQ(contraction_at(t, 10), 0);
  t.pitch_deg = {0};
  t.contraction = {1.5};
  EXPECT_EQ(contraction_at(t, 30), 1.5);
}

TEST(ContractionTable, ValidationNamesTheBadRow) {
  ContractionTable t = table();
  EXPECT_TRUE(error_message(validate_contraction_table(t)).empty());
  t.pitch_deg[2] = -1;
  EXPECT_NE(error_message(validate_contraction_table(t)).find("row 3"), std::string::npos);
  t = table();
  t.contraction.pop_back();
  EXPECT_FALSE(error_message(validate_contraction_table(t)).empty());
}
