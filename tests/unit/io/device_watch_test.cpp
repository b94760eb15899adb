// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The wait for an absent serial device: real inotify on a scratch directory.
#include "behave/io/device_watch.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "support/process.hpp"

namespace behave::io {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

class DeviceWatchTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::scratch_dir(); }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs the I/O context until the watch fires or `wait` passes; whether it fired. inotify
  // delivers within microseconds, so the short wait of the negative cases is ample.
  bool fires_after(const std::function<void()>& change, std::chrono::milliseconds wait = 5s) {
    asio::post(io_, change);
    const auto deadline = std::chrono::steady_clock::now() + wait;
    while (!fired_ && std::chrono::steady_clock::now() < deadline)
      io_.run_for(50ms);
    return fired_;
  }
  bool arm(const fs::path& device) {
    return watch_.arm(device.string(), [this] { fired_ = true; });
  }

  fs::path dir_;
  asio::io_context io_;
  DeviceWatch watch_{io_};
  bool fired_ = false;
};

TEST_F(DeviceWatchTest, FiresWhenTheDeviceIsCreated) {
  ASSERT_TRUE(arm(dir_ / "create2"));
  EXPECT_TRUE(fires_after([&] { std::ofstream(dir_ / "create2") << ""; }));
}

TEST_F(DeviceWatchTest, FiresWhenALinkToTheDeviceAppears) {
  std::ofstream(dir_ / "ttyUSB0") << "";
  ASSERT_TRUE(arm(dir_ / "create2"));
  EXPECT_TRUE(fires_after([&] { fs::create_symlink(dir_ / "ttyUSB0", dir_ / "create2"); }));
}

TEST_F(DeviceWatchTest, IgnoresOtherEntriesInTheDirectory) {
  ASSERT_TRUE(arm(dir_ / "create2"));
  EXPECT_FALSE(fires_after([&] { std::ofstream(dir_ / "ttyUSB1") << ""; }, 500ms));
  EXPECT_TRUE(watch_.armed());
  EXPECT_TRUE(fires_after([&] { std::ofstream(dir_ / "create2") << ""; }));
}

TEST_F(DeviceWatchTest, FiresAtOnceWhenTheDeviceIsAlreadyThere) {
  std::ofstream(dir_ / "create2") << "";
  ASSERT_TRUE(arm(dir_ / "create2"));
  EXPECT_TRUE(fires_after([] {}));
}

TEST_F(DeviceWatchTest, AMissingDirectoryIsWatchedFromTheNearestOneThatExists) {
  const auto device = dir_ / "serial" / "by-id" / "usb-FTDI";
  const auto point = watch_point(device);
  EXPECT_EQ(point.directory, dir_);
  EXPECT_EQ(point.name, "serial");
  ASSERT_TRUE(arm(device));
  EXPECT_TRUE(fires_after([&] { fs::create_directories(dir_ / "serial" / "by-id"); }));
}

TEST_F(DeviceWatchTest, ACancelledWatchNeverFires) {
  ASSERT_TRUE(arm(dir_ / "create2"));
  watch_.cancel();
  EXPECT_FALSE(watch_.armed());
  EXPECT_FALSE(fires_after([&] { std::ofstream(dir_ / "create2") << ""; }, 500ms));
}

}  // namespace
}  // namespace behave::io
