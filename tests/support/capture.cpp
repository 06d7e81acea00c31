#include "support/capture.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace droplab::test {

Captured Capture(const std::function<int()>& command) {
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  Captured c;
  c.code = command();
  c.out = testing::internal::GetCapturedStdout();
  c.err = testing::internal::GetCapturedStderr();
  std::fputs(c.out.c_str(), stdout);
  std::fputs(c.err.c_str(), stderr);
  std::fflush(stdout);
  return c;
}

}  // namespace droplab::test
