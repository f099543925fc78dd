// The interrupt handler: the first signal only raises the flag, the second kills.
#include "core/interrupt.h"

#include <gtest/gtest.h>
#include <signal.h>

#include <cstdlib>

namespace foresight {
namespace {

TEST(Interrupt, FirstSignalRaisesTheFlagAndTheProcessLivesOn) {
  InstallInterruptHandler();
  EXPECT_FALSE(InterruptRequested().load());
  raise(SIGTERM);
  EXPECT_TRUE(InterruptRequested().load());
}

TEST(InterruptDeathTest, SecondSignalKills) {
  EXPECT_EXIT(
      {
        InstallInterruptHandler();
        raise(SIGINT);
        raise(SIGINT);
        std::exit(0);  // not reached when the second signal kills
      },
      testing::KilledBySignal(SIGINT), "interrupted");
}

}  // namespace
}  // namespace foresight
