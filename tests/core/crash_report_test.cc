#include "core/crash_report.h"

#include <gtest/gtest.h>
#include <signal.h>

namespace foresight {
namespace {

void CrashHere() {
  InstallCrashReport();
  raise(SIGSEGV);
}

TEST(CrashReportDeathTest, PrintsTheStackAndStillDiesOfTheSignal) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      CrashHere(), testing::KilledBySignal(SIGSEGV),
      "fatal signal SIGSEGV at pc 0x[0-9a-f]+, fault address 0x[0-9a-f]+ in [^\n]*; stack of "
      "the crashing thread:\n(.|\n)*end of stack");
}

TEST(CrashReportDeathTest, NamesAbort) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        InstallCrashReport();
        abort();
      },
      testing::KilledBySignal(SIGABRT), "fatal signal SIGABRT");
}

}  // namespace
}  // namespace foresight
