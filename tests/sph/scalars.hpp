// A named scalar of a case's measures or run summary (sph/case.hpp); a
// missing name fails the test and reads NaN, which fails any bound.
#pragma once

#include "sph/case.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

inline double scalar(const sph::Scalars& s, const std::string& name) {
  for (const auto& [key, value] : s)
    if (key == name) return value;
  ADD_FAILURE() << "no scalar " << name;
  return NAN;
}
