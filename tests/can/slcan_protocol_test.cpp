#include "drivers/can/slcan_protocol.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace slcan = ravon::drivers::can::slcan;
using ravon::hal::CanFrame;

TEST(SlcanProtocol, ParsesStandardDataFrameWithTimeStamp) {
  const auto parsed = slcan::parse_frame("t1803112233EA60");
  ASSERT_FALSE(parsed) << "EA60 = 60000 ms is out of range";
  const auto ok = slcan::parse_frame("t180311223301F4");
  ASSERT_TRUE(ok) << ok.error();
  EXPECT_EQ(ok->frame.id, 0x180U);
  EXPECT_FALSE(ok->frame.extended);
  EXPECT_EQ(ok->frame.length, 3);
  EXPECT_EQ(ok->frame.data[0], 0x11);
  EXPECT_EQ(ok->frame.data[2], 0x33);
  EXPECT_EQ(ok->timestamp_ms, 500);
}

TEST(SlcanProtocol, ParsesExtendedRemoteAndFdFrames) {
  const auto extended = slcan::parse_frame("T01ABCDEF28899");
  ASSERT_TRUE(extended) << extended.error();
  EXPECT_TRUE(extended->frame.extended);
  EXPECT_EQ(extended->frame.id, 0x1ABCDEFU);
  EXPECT_FALSE(extended->timestamp_ms);

  const auto remote = slcan::parse_frame("r7FF8");
  ASSERT_TRUE(remote) << remote.error();
  EXPECT_TRUE(remote->frame.remote);
  EXPECT_EQ(remote->frame.length, 8);

  std::string fd_line = "d123C";  // DLC code C = 24 bytes
  for (int i = 0; i < 24; ++i) fd_line += "A5";
  const auto fd = slcan::parse_frame(fd_line);
  ASSERT_TRUE(fd) << fd.error();
  EXPECT_TRUE(fd->frame.fd);
  EXPECT_EQ(fd->frame.length, 24);
  EXPECT_EQ(fd->frame.data[23], 0xA5);
}

TEST(SlcanProtocol, FormatsAndParsesBackEveryKind) {
  for (const bool extended : {false, true}) {
    for (const bool fd : {false, true}) {
      CanFrame frame;
      frame.id = extended ? 0x12345678U : 0x5A5U;
      frame.extended = extended;
      frame.fd = fd;
      frame.length = fd ? 64 : 8;
      for (std::size_t i = 0; i < frame.length; ++i) frame.data[i] = static_cast<std::uint8_t>(i * 7);
      const auto line = slcan::format_frame(frame);
      ASSERT_TRUE(line) << line.error();
      ASSERT_EQ(line->back(), '\r');
      const auto parsed = slcan::parse_frame(std::string_view(*line).substr(0, line->size() - 1));
      ASSERT_TRUE(parsed) << parsed.error();
      EXPECT_EQ(parsed->frame.id, frame.id);
      EXPECT_EQ(parsed->frame.extended, extended);
      EXPECT_EQ(parsed->frame.fd, fd);
      EXPECT_EQ(parsed->frame.length, frame.length);
      EXPECT_EQ(parsed->frame.data, frame.data);
    }
  }
}

TEST(SlcanProtocol, RejectsMalformedLinesSayingWhy) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "empty"},
      {"x123", "unknown frame type"},
      {"t12", "too short"},
      {"tG0080", "identifier is not hexadecimal"},
      {"t8001", "identifier out of range"},
      {"t1239", "DLC above 8"},
      {"t1233AABB", "fewer data bytes"},
      {"t1231ZZ", "data byte is not hexadecimal"},
      {"t1231AA12", "2 trailing characters"},
      {"t1231AA12G4", "time stamp is not hexadecimal"},
      {"T1FFFFFFF1", "fewer data bytes"},
      {"T2000000000", "identifier out of range"},
  };
  for (const auto& [line, why] : cases) {
    const auto parsed = slcan::parse_frame(line);
    ASSERT_FALSE(parsed) << line;
    EXPECT_NE(parsed.error().find(why), std::string::npos) << line << ": " << parsed.error();
  }
}

TEST(SlcanProtocol, BitrateCommands) {
  EXPECT_EQ(slcan::bitrate_command(10'000), "S0");
  EXPECT_EQ(slcan::bitrate_command(500'000), "S6");
  EXPECT_EQ(slcan::bitrate_command(1'000'000), "S8");
  EXPECT_FALSE(slcan::bitrate_command(83'333));
}

TEST(SlcanProtocol, FormatRefusesWhatSlcanCannotCarry) {
  CanFrame fd;
  fd.fd = true;
  fd.length = 13;  // no FD DLC for 13 bytes
  EXPECT_FALSE(slcan::format_frame(fd));
  CanFrame classic;
  classic.length = 9;
  EXPECT_FALSE(slcan::format_frame(classic));
}

TEST(SlcanLineSplitter, SplitsAcrossReadsAndSeesRefusalsAndOverlongLines) {
  slcan::LineSplitter splitter;
  splitter.append("t1230\rt12");
  auto item = splitter.next();
  ASSERT_TRUE(item);
  EXPECT_EQ(item->kind, slcan::LineSplitter::Kind::kLine);
  EXPECT_EQ(item->line, "t1230");
  EXPECT_FALSE(splitter.next());
  splitter.append("31AA\r\n\a");
  item = splitter.next();
  ASSERT_TRUE(item);
  EXPECT_EQ(item->line, "t1231AA");
  item = splitter.next();
  ASSERT_TRUE(item);
  EXPECT_EQ(item->kind, slcan::LineSplitter::Kind::kRefusal);

  splitter.append(std::string(slcan::kMaxLineLength + 10, '7') + "\rt1230\r");
  item = splitter.next();
  ASSERT_TRUE(item);
  EXPECT_EQ(item->kind, slcan::LineSplitter::Kind::kOverlong);
  item = splitter.next();
  ASSERT_TRUE(item);
  EXPECT_EQ(item->line, "t1230");
}
