#include "slv/TransferTable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace slv;

TEST(TransferTable, ExtinctionFromOpacityPerUnitDistance)
{
  const float rgb[6] = { 1, 0, 0, 0, 0, 1 };
  const float a[2] = { 0.5f, 0.0f };
  TransferTable t = TransferTable::fromSamples(10, 20, rgb, a, 2, 2.0);
  // alpha 0.5 per 2 units: sigma = ln 2 / 2.
  EXPECT_NEAR(t.lookup(10).sigma, std::log(2.0) / 2, 1e-7);
  EXPECT_FLOAT_EQ(t.lookup(15).r, 0.5f);
  EXPECT_FLOAT_EQ(t.lookup(15).b, 0.5f);
  // Clamped outside the range; NaN maps to the NaN entry, transparent
  // until set.
  EXPECT_FLOAT_EQ(t.lookup(-1e30).r, 1.0f);
  EXPECT_FLOAT_EQ(t.lookup(1e30).b, 1.0f);
  EXPECT_EQ(t.lookup(std::numeric_limits<double>::quiet_NaN()).sigma, 0.0f);
  t.setNan(0, 1, 0, 0.5);
  EXPECT_EQ(t.lookup(std::numeric_limits<double>::quiet_NaN()).g, 1.0f);
  EXPECT_NEAR(t.lookup(std::numeric_limits<double>::quiet_NaN()).sigma, std::log(2.0) / 2, 1e-7);
}

TEST(TransferTable, OpaqueAndInvalidOpacitiesStayFinite)
{
  const float rgb[6] = { 1, 1, 1, 1, 1, 1 };
  const float a[2] = { 1.0f, std::numeric_limits<float>::quiet_NaN() };
  TransferTable t = TransferTable::fromSamples(0, 1, rgb, a, 2, 1.0);
  EXPECT_TRUE(std::isfinite(t.entries[0].sigma));
  EXPECT_GT(t.entries[0].sigma, 15.0f);
  EXPECT_EQ(t.entries[1].sigma, 0.0f);
}
