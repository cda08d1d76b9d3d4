// What the dynamic loader maps when `ltlc` starts (docs/benchmarks.md, "Start-up"):
// in builds that link the forwarders of cli/lazy_libraries.cpp, neither NLopt nor
// METIS, which the executable loads on first use.  The list is the loader's own
// (LD_TRACE_LOADED_OBJECTS, what ldd prints), so a DT_NEEDED entry that comes back
// through a new dependency fails here.
#include <gtest/gtest.h>

#include <string>

#include "tests/support/command.h"

namespace {

TEST(Startup, LoadsNeitherNloptNorMetis) {
#ifndef LTLC_TEST_LAZY_LIBRARIES
  GTEST_SKIP() << "this build's ltlc links NLopt and METIS directly";
#else
  const ltlc::test::CommandResult r = ltlc::test::run_command(
      "LD_TRACE_LOADED_OBJECTS=1", std::string(LTLC_BINARY), "ltlc-startup-test");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("libc.so"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("libnlopt"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("libmetis"), std::string::npos) << r.out;
#endif
}

}  // namespace
