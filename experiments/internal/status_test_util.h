// Test helper: take the value of a StatusOr or fail the test with its status
// (dereferencing a StatusOr that holds an error is undefined behaviour).
//
//   VAMRMP_ASSERT_OK_AND_ASSIGN(const Scenario cage, MakeScenario({"cage", 4, true}));
#ifndef VAMRMP_EXPERIMENTS_INTERNAL_STATUS_TEST_UTIL_H_
#define VAMRMP_EXPERIMENTS_INTERNAL_STATUS_TEST_UTIL_H_

#include <utility>

#include "gtest/gtest.h"

#define VAMRMP_STATUS_TEST_CONCAT_INNER(a, b) a##b
#define VAMRMP_STATUS_TEST_CONCAT(a, b) VAMRMP_STATUS_TEST_CONCAT_INNER(a, b)

// Only in functions returning void (it uses ASSERT_TRUE).
#define VAMRMP_ASSERT_OK_AND_ASSIGN(lhs, rexpr) \
  VAMRMP_ASSERT_OK_AND_ASSIGN_IMPL(VAMRMP_STATUS_TEST_CONCAT(statusor_, __LINE__), lhs, rexpr)

#define VAMRMP_ASSERT_OK_AND_ASSIGN_IMPL(tmp, lhs, rexpr)  \
  auto tmp = (rexpr);                                      \
  ASSERT_TRUE(tmp.ok()) << #rexpr << ": " << tmp.status(); \
  lhs = *std::move(tmp)

#endif  // VAMRMP_EXPERIMENTS_INTERNAL_STATUS_TEST_UTIL_H_
