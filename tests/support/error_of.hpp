#pragma once
// Test support: the message of the walk::Error a call throws, and a substring check on it.
//   EXPECT_CONTAINS(walk::test::errorOf([&] { load(...); }), "steps[2].position");

#include <gtest/gtest.h>

#include <exception>
#include <string>

#include "walk/core/error.hpp"

namespace walk::test {

/// The message of the walk::Error thrown by f; fails the test if none, or another exception, is
/// thrown.
template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const walk::Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected walk::Error, got another exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected walk::Error, nothing was thrown";
  return {};
}

}  // namespace walk::test

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "message: " << (haystack)
