// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The FTDI latency timer, against a scratch directory laid out as sysfs is.
#include "behave/io/latency_timer.hpp"

#include <fstream>

#include <gtest/gtest.h>

#include "support/process.hpp"

namespace behave::io {
namespace {

namespace fs = std::filesystem;

class LatencyTimerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = test::scratch_dir();
    fs::create_directories(root_ / "dev");
    fs::create_directories(root_ / "sys" / "ttyUSB0");
    std::ofstream(root_ / "dev" / "ttyUSB0") << "";
    fs::create_symlink(root_ / "dev" / "ttyUSB0", root_ / "dev" / "create2");  // udev's link
  }
  void TearDown() override { fs::remove_all(root_); }
  void timer_holds(const std::string& text) {
    std::ofstream(root_ / "sys" / "ttyUSB0" / "latency_timer") << text;
  }
  std::string timer_text() {
    std::ifstream in(root_ / "sys" / "ttyUSB0" / "latency_timer");
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  LatencyTimerResult set() {
    return set_latency_timer_1ms((root_ / "dev" / "create2").string(), root_ / "sys");
  }
  fs::path root_;
};

TEST_F(LatencyTimerTest, SixteenMillisecondsIsSetToOneThroughTheLinksRealName) {
  timer_holds("16\n");
  const auto r = set();
  EXPECT_EQ(r.outcome, LatencyTimer::set_to_1ms);
  EXPECT_EQ(r.was_ms, 16);
  EXPECT_EQ(r.file, root_ / "sys" / "ttyUSB0" / "latency_timer");
  EXPECT_EQ(timer_text(), "1\n");
}

TEST_F(LatencyTimerTest, OneMillisecondAlreadyIsLeftAlone) {
  timer_holds("1\n");
  EXPECT_EQ(set().outcome, LatencyTimer::already_1ms);
}

TEST_F(LatencyTimerTest, AnAdapterWithoutOneIsLeftAlone) {
  EXPECT_EQ(set().outcome, LatencyTimer::absent);  // no latency_timer file
  EXPECT_EQ(set_latency_timer_1ms((root_ / "dev" / "missing").string(), root_ / "sys").outcome,
            LatencyTimer::absent);
}

TEST_F(LatencyTimerTest, ATimerThatCannotBeWrittenIsReported) {
  timer_holds("16\n");
  // A write that fails whoever runs it (root ignores file modes): the file is on a full
  // device. /dev/full is the portable way to get ENOSPC on every write.
  fs::remove(root_ / "sys" / "ttyUSB0" / "latency_timer");
  fs::create_symlink("/dev/full", root_ / "sys" / "ttyUSB0" / "latency_timer");
  EXPECT_EQ(set().outcome, LatencyTimer::not_writable);
}

}  // namespace
}  // namespace behave::io
