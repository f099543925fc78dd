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
  EXPECT_EXIT(CrashHere(), testing::KilledBySignal(SIGSEGV),
              "fatal signal SIGSEGV at pc 0x[0-9a-f]+, fault address 0x[0-9a-f]+ in [^\n]*\n"
              "(.|\n)*stack of the crashing thread:\n(.|\n)*end of stack");
}

// A call through a null function pointer (the device's demo crash): pc 0, and the return
// address on top of the stack names the calling object.
void CallNull() {
  InstallCrashReport();
  void (*volatile fn)() = nullptr;
  fn();
}

TEST(CrashReportDeathTest, NamesTheCallerOfANullFunctionPointer) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(CallNull(), testing::KilledBySignal(SIGSEGV),
              "at pc 0x0+, fault address 0x0+ in no mapped object(.|\n)*above sp:\n  sp\\+0x0+: "
              "0x[0-9a-f]+ in [^\n]*core_test");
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
