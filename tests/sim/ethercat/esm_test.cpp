// The EtherCAT state machine of a slave: allowed steps, refusals with their AL status codes,
// error acknowledge, the watchdog fall-back and the working counter per state.
#include <gtest/gtest.h>

#include "mrtsltp/sim/ethercat/esm.hpp"

namespace mrtsltp::sim::ethercat {
namespace {

TEST(EthercatEsm, StartsInInitAndStepsUpToOpAfterOutputs) {
  Esm esm;
  EXPECT_EQ(esm.status().state, AlState::kInit);
  EXPECT_EQ(esm.working_counter(), 0);
  esm.write_control(0x02);
  EXPECT_EQ(esm.status().state, AlState::kPreOp);
  EXPECT_EQ(esm.working_counter(), 0);
  esm.write_control(0x04);
  EXPECT_EQ(esm.status().state, AlState::kSafeOp);
  EXPECT_EQ(esm.working_counter(), 1);  // inputs valid, outputs not yet
  EXPECT_TRUE(esm.inputs_valid());
  EXPECT_FALSE(esm.outputs_valid());
  esm.frame_received();
  esm.write_control(0x08);
  EXPECT_EQ(esm.status().state, AlState::kOp);
  EXPECT_EQ(esm.working_counter(), 3);
  EXPECT_FALSE(esm.status().error);
  EXPECT_EQ(esm.status().register_value(), 0x08);
}

TEST(EthercatEsm, SafeOpToOpWithoutOutputsIsRefused) {
  Esm esm;
  esm.write_control(0x02);
  esm.frame_received();  // a frame in Pre-Op does not count: outputs are not mapped there
  esm.write_control(0x04);
  esm.write_control(0x08);
  EXPECT_EQ(esm.status().state, AlState::kSafeOp);
  EXPECT_TRUE(esm.status().error);
  EXPECT_EQ(esm.status().code, al_status_code::kNoValidOutputs);
  EXPECT_EQ(esm.status().register_value(), 0x14);
}

TEST(EthercatEsm, SkippingStatesIsAnInvalidStateChange) {
  Esm esm;
  esm.write_control(0x08);  // Init -> Op
  EXPECT_EQ(esm.status().state, AlState::kInit);
  EXPECT_EQ(esm.status().code, al_status_code::kInvalidStateChange);
  // The error blocks every request until acknowledged ...
  esm.write_control(0x02);
  EXPECT_EQ(esm.status().state, AlState::kInit);
  EXPECT_TRUE(esm.status().error);
  // ... and the acknowledge clears it and runs the request.
  esm.write_control(0x02 | kAlErrorBit);
  EXPECT_EQ(esm.status().state, AlState::kPreOp);
  EXPECT_FALSE(esm.status().error);
  EXPECT_EQ(esm.status().code, al_status_code::kNoError);
  esm.write_control(0x08);  // Pre-Op -> Op
  EXPECT_EQ(esm.status().code, al_status_code::kInvalidStateChange);
}

TEST(EthercatEsm, BootstrapAndUnknownStatesAreRefused) {
  Esm esm;
  esm.write_control(0x03);
  EXPECT_EQ(esm.status().code, al_status_code::kBootstrapNotSupported);
  esm.write_control(0x05 | kAlErrorBit);
  EXPECT_EQ(esm.status().code, al_status_code::kUnknownState);
  EXPECT_EQ(esm.status().state, AlState::kInit);
}

TEST(EthercatEsm, DownToAnyLowerStateDirectly) {
  Esm esm;
  esm.write_control(0x02);
  esm.write_control(0x04);
  esm.frame_received();
  esm.write_control(0x08);
  esm.write_control(0x01);
  EXPECT_EQ(esm.status().state, AlState::kInit);
  EXPECT_FALSE(esm.status().error);
}

TEST(EthercatEsm, WatchdogDropsOpToSafeOpWithError) {
  Esm esm;
  esm.write_control(0x02);
  esm.write_control(0x04);
  esm.frame_received();
  esm.write_control(0x08);
  esm.watchdog_expired();
  EXPECT_EQ(esm.status().state, AlState::kSafeOp);
  EXPECT_TRUE(esm.status().error);
  EXPECT_EQ(esm.status().code, al_status_code::kSyncManagerWatchdog);
  EXPECT_EQ(esm.working_counter(), 1);
  // Back to Op: acknowledge, and new outputs are needed in this stay in Safe-Op.
  esm.write_control(0x08 | kAlErrorBit);
  EXPECT_EQ(esm.status().code, al_status_code::kNoValidOutputs);
  esm.frame_received();
  esm.write_control(0x08 | kAlErrorBit);
  EXPECT_EQ(esm.status().state, AlState::kOp);
  EXPECT_FALSE(esm.status().error);
}

}  // namespace
}  // namespace mrtsltp::sim::ethercat
