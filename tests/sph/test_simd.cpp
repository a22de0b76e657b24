// The pair loops' vector helpers (sph/simd.hpp): the packed gather returns
// exactly the doubles of the one-by-one gather, and the row-end store writes
// only the valid lanes.
#include "sph/simd.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using sph::simd::kLanes;
using sph::simd::Vec;

TEST(Simd, GatherFieldsMatchesTheGatherOfEachField) {
  constexpr int kStride = 8, n = 11;
  alignas(64) double records[kStride * n];
  for (int i = 0; i < kStride * n; ++i) records[i] = 1.0 / (i + 3);  // every value distinct
  const int idx[kLanes] = {7, 0, 10, 7};                               // repeats allowed
  const auto low = sph::simd::gather_fields<kStride, 0>(records, idx);
  const auto high = sph::simd::gather_fields<kStride, 4>(records, idx);
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < kLanes; ++i) {
      EXPECT_EQ(low[j][i], records[kStride * idx[i] + j]) << "field " << j << " lane " << i;
      EXPECT_EQ(high[j][i], records[kStride * idx[i] + 4 + j]) << "field " << 4 + j << " lane " << i;
    }
  }
}

TEST(Simd, StoreValidLeavesTheLanesPastTheRowAlone) {
  const Vec v([](auto i) { return 10.0 + static_cast<double>(i); });
  for (int valid = 0; valid <= kLanes + 1; ++valid) {
    std::vector<double> out(kLanes, -1.0);
    sph::simd::store_valid(v, out.data(), valid);
    for (int i = 0; i < kLanes; ++i) EXPECT_EQ(out[i], i < valid ? 10.0 + i : -1.0) << "valid " << valid;
  }
}

TEST(Simd, FillPastSetsOnlyTheLanesPastTheRow) {
  for (int valid = 0; valid <= kLanes; ++valid) {
    Vec v = 1.0;
    sph::simd::fill_past(v, valid, 7.0);
    for (int i = 0; i < kLanes; ++i) EXPECT_EQ(v[i], i < valid ? 1.0 : 7.0) << "valid " << valid;
  }
}

}  // namespace
