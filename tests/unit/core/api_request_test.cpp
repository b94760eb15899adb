// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/core/api_request.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace behave::core {
namespace {

using ::testing::HasSubstr;
using Kind = ApiRequest::Kind;

TEST(ApiRequest, ParsesEveryClass) {
  EXPECT_EQ(parse_api_request(R"({"class":"status"})")->kind, Kind::status);
  EXPECT_EQ(parse_api_request(R"({"class":"stats"})")->kind, Kind::stats);
  EXPECT_EQ(parse_api_request(R"({"class":"reload"})")->kind, Kind::reload);
  EXPECT_EQ(parse_api_request(R"({"class":"locate","id":"l"})")->kind, Kind::locate);
  auto mode = parse_api_request(R"({"class":"mode","mode":"undock"})");
  ASSERT_TRUE(mode);
  EXPECT_EQ(mode->mode, ModeRequest::undock);
  auto enable = parse_api_request(R"({"class":"enable","name":"docking"})");
  ASSERT_TRUE(enable);
  EXPECT_EQ(enable->name, "docking");
  EXPECT_EQ(parse_api_request(R"({"class":"disable","name":"x"})")->kind, Kind::disable);
  auto drive =
      parse_api_request(R"({"class":"drive","left_mm_s":-50,"right_mm_s":75.5,"for_s":0.2})");
  ASSERT_TRUE(drive);
  EXPECT_EQ(drive->left_mm_s, -50);
  EXPECT_EQ(drive->right_mm_s, 75.5);
  EXPECT_EQ(*drive->for_s, 0.2);
  auto watch = parse_api_request(R"({"class":"watch","rate_hz":20,"id":"w1"})");
  ASSERT_TRUE(watch);
  EXPECT_TRUE(watch->watch_on);
  EXPECT_EQ(watch->rate_hz, 20);
  EXPECT_EQ(watch->id, "w1");
  EXPECT_FALSE(parse_api_request(R"({"class":"watch","enable":false})")->watch_on);
  auto record = parse_api_request(R"({"class":"record"})");
  ASSERT_TRUE(record);
  EXPECT_EQ(record->kind, Kind::record);
  EXPECT_TRUE(record->record_on);
  EXPECT_FALSE(parse_api_request(R"({"class":"record","enable":false})")->record_on);
}

TEST(ApiRequest, OnlyChangesNeedPermission) {
  EXPECT_FALSE(parse_api_request(R"({"class":"status"})")->changes());
  EXPECT_FALSE(parse_api_request(R"({"class":"watch"})")->changes());
  EXPECT_FALSE(parse_api_request(R"({"class":"record"})")->changes());  // the link, as read
  EXPECT_TRUE(parse_api_request(R"({"class":"mode","mode":"idle"})")->changes());
  EXPECT_TRUE(parse_api_request(R"({"class":"reload"})")->changes());
  EXPECT_TRUE(parse_api_request(R"({"class":"locate"})")->changes());  // it makes a noise
}

void expect_error(const char* line, const char* message) {
  auto r = parse_api_request(line);
  ASSERT_FALSE(r) << line;
  EXPECT_THAT(r.error(), HasSubstr(message)) << line;
}

TEST(ApiRequest, EveryMalformedRequestSaysWhatIsWrong) {
  expect_error("{\"class\":", "not valid JSON");
  expect_error("\x01\x02\xff garbage", "not valid JSON");
  expect_error("[1,2]", "a request is a JSON object");
  expect_error("{}", "needs a \"class\" string");
  expect_error(R"({"class":7})", "needs a \"class\" string");
  expect_error(R"({"class":"launch"})", "unknown class 'launch'");
  expect_error(R"({"class":"mode"})", "mode: needs \"mode\"");
  expect_error(R"({"class":"mode","mode":"turbo"})", "unknown mode 'turbo'");
  expect_error(R"({"class":"enable"})", "enable: needs \"name\"");
  expect_error(R"({"class":"disable","name":""})", "disable: needs \"name\"");
  expect_error(R"({"class":"drive","left_mm_s":1})", "finite numbers");
  expect_error(R"({"class":"drive","left_mm_s":"1","right_mm_s":1})", "finite numbers");
  expect_error(R"({"class":"drive","left_mm_s":1,"right_mm_s":1,"for_s":-1})", "\"for_s\" must be");
  expect_error(R"({"class":"watch","rate_hz":0})", "\"rate_hz\" must be");
  expect_error(R"({"class":"watch","enable":"yes"})", "\"enable\" must be true or false");
  expect_error(R"({"class":"record","enable":1})", "record: \"enable\" must be true or false");
  expect_error(R"({"class":"status","id":5})", "\"id\" must be a string");
}

// Every number a request carries is bounded, not only finite.
TEST(ApiRequest, NumbersOutsideTheirBoundsAreRefused) {
  expect_error(R"({"class":"drive","left_mm_s":501,"right_mm_s":1})", "within ±500 mm/s");
  expect_error(R"({"class":"drive","left_mm_s":1,"right_mm_s":-1e300})", "within ±500 mm/s");
  expect_error(R"({"class":"drive","left_mm_s":1,"right_mm_s":1,"for_s":1e9})", "in (0, 60]");
  expect_error(R"({"class":"watch","rate_hz":1e12})", "in (0, 1000]");
  expect_error(R"({"class":"watch","rate_hz":-1e-12})", "in (0, 1000]");
  // A tiny rate parses; the server clamps it to its minimum (a test there shows it).
  EXPECT_TRUE(parse_api_request(R"({"class":"watch","rate_hz":1e-12})"));
}

TEST(ApiRequest, TheIdOfALineThatFailsIsFoundForItsErrorReply) {
  EXPECT_EQ(request_id(R"({"class":"launch","id":"x7"})"), "x7");
  EXPECT_EQ(request_id(R"({"class":"drive","left_mm_s":"fast","id":"d1"})"), "d1");
  EXPECT_EQ(request_id(R"({"class":"status","id":5})"), "");
  EXPECT_EQ(request_id("not json"), "");
  EXPECT_EQ(request_id("{\"id\":\"" + std::string(65, 'a') + "\"}"), "");
}

TEST(ApiRequest, HugeNumbersAreNotFinite) {
  EXPECT_FALSE(parse_api_request(R"({"class":"drive","left_mm_s":1e999,"right_mm_s":1})"));
}

// The one conversion the daemon's API and a replayed recording share.
TEST(ApiRequest, AChangeBecomesTheControlRequestTheControlThreadTakes) {
  const std::vector<std::string> names{"docking", "avoid", "wall"};
  const auto convert = [&](std::string_view line) {
    return to_control_request(*parse_api_request(line), names);
  };
  const auto mode = convert(R"({"class":"mode","mode":"dock"})");
  ASSERT_TRUE(mode);
  EXPECT_EQ(mode->kind, ControlRequest::Kind::mode);
  EXPECT_EQ(mode->mode, ModeRequest::dock);
  const auto off = convert(R"({"class":"disable","name":"wall"})");
  ASSERT_TRUE(off);
  EXPECT_EQ(off->kind, ControlRequest::Kind::disable);
  EXPECT_EQ(off->behaviour, 2);
  const auto drive = convert(R"({"class":"drive","left_mm_s":-50,"right_mm_s":80,"for_s":1.5})");
  ASSERT_TRUE(drive);
  EXPECT_EQ(drive->drive.left_mm_s, -50);
  EXPECT_EQ(drive->drive.right_mm_s, 80);
  EXPECT_EQ(drive->drive_for, std::chrono::milliseconds(1500));
  const auto untimed = convert(R"({"class":"drive","left_mm_s":1,"right_mm_s":1})");
  ASSERT_TRUE(untimed);
  EXPECT_LT(untimed->drive_for.count(), 0);  // as long as the dead-man allows
  const auto locate = convert(R"({"class":"locate"})");
  ASSERT_TRUE(locate);
  EXPECT_EQ(locate->kind, ControlRequest::Kind::locate);
  const auto unknown = convert(R"({"class":"enable","name":"spiral"})");
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error(), "no behaviour 'spiral' (docking, avoid, wall)");
  EXPECT_FALSE(convert(R"({"class":"reload"})"));
  EXPECT_FALSE(convert(R"({"class":"status"})"));
}

TEST(ApiRequest, ModeRequestsAreNamedAsTheApiSpellsThem) {
  for (const auto* text : {"idle", "auto", "manual", "dock", "undock"})
    EXPECT_EQ(name(*parse_mode_request(text)), text);
  EXPECT_EQ(name(ModeRequest::none), "none");
}

}  // namespace
}  // namespace behave::core
