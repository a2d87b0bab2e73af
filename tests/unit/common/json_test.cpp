// kestrel_json: the rounding every writer applies, how NaN is written and read back, strings no
// hand-written escaper handled, and the errors a reader gets.
#include "kestrel/common/json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

using kestrel::json::Json;

TEST(Json, RoundsToTheDecimalsAReportShows) {
  // As printf's %.3f shows them (the value the hand-written writers printed).
  EXPECT_EQ(kestrel::json::rounded(0.11449, 3), 0.114);
  EXPECT_EQ(kestrel::json::rounded(0.1145, 3), 0.115);  // stored as 0.114500000000000004551...
  EXPECT_EQ(kestrel::json::rounded(-2.25, 1), -2.2);    // an exact tie goes to the even digit
  EXPECT_EQ(kestrel::json::rounded(2.5, 0), 2.0);
  EXPECT_EQ(kestrel::json::rounded(1e9, 3), 1e9);
  EXPECT_EQ(kestrel::json::rounded(1e300, 3), 1e300);
  EXPECT_TRUE(std::isnan(kestrel::json::rounded(std::nan(""), 3)));
  EXPECT_EQ(kestrel::json::rounded(std::numeric_limits<double>::infinity(), 3), std::numeric_limits<double>::infinity());
  // As an ostream's default precision (6 significant digits) shows them.
  EXPECT_EQ(kestrel::json::significant(0.0447025123, 6), 0.0447025);
  EXPECT_EQ(kestrel::json::significant(93015.4, 6), 93015.4);
  EXPECT_EQ(kestrel::json::significant(1234567.0, 6), 1234570.0);
  EXPECT_EQ(kestrel::json::significant(0.0, 6), 0.0);
  Json j;
  j["a"] = kestrel::json::rounded(0.1 + 0.2, 3);  // 0.30000000000000004 unrounded
  j["b"] = kestrel::json::rounded(2.0, 3);
  EXPECT_EQ(kestrel::json::to_text(j, -1), "{\"a\":0.3,\"b\":2.0}\n");
}

TEST(Json, NotFiniteIsWrittenAsNullAndReadBackAsTheReadersChoice) {
  Json j;
  j["nan"] = std::nan("");
  j["inf"] = std::numeric_limits<double>::infinity();
  j["x"] = 1.5;
  const std::string text = kestrel::json::to_text(j, -1);
  EXPECT_EQ(text, "{\"nan\":null,\"inf\":null,\"x\":1.5}\n");
  const Json back = kestrel::json::parse(text, "test");
  EXPECT_EQ(kestrel::json::number_at(back, "/nan", -7.0), -7.0);
  EXPECT_EQ(kestrel::json::number_at(back, "/inf", 3.0), 3.0);
  EXPECT_EQ(kestrel::json::number_at(back, "/x", 3.0), 1.5);
}

TEST(Json, EveryStringComesBackAsItWent) {
  // A quote, a backslash, a newline, a tab, control characters, a NUL, a DEL and UTF-8 text.
  std::string nasty = "say \"hi\"\\ back\nnext\tcol \x01 \x1f \x7f end \xc3\xa9";
  nasty += '\0';
  nasty += "after the NUL";
  Json j;
  j[nasty] = nasty;
  const std::string text = kestrel::json::to_text(j);
  // No raw control character in the file: only the newlines of the indentation.
  for (char c : text) {
    if (static_cast<unsigned char>(c) < 0x20) {
      EXPECT_EQ(c, '\n') << text;
    }
  }
  const Json back = kestrel::json::parse(text, "test");
  ASSERT_TRUE(back.contains(nasty)) << text;
  EXPECT_EQ(back[nasty].get<std::string>(), nasty);
}

TEST(Json, BytesThatAreNotUtf8AreReplacedNotFatal) {
  Json j;
  j["path"] = std::string("/tmp/\xff\xfe/report.json");
  const Json back = kestrel::json::parse(kestrel::json::to_text(j), "test");
  EXPECT_EQ(back["path"].get<std::string>(), "/tmp/\xef\xbf\xbd\xef\xbf\xbd/report.json");  // two U+FFFD
}

TEST(Json, ErrorsNameTheFileTheOffsetAndTheKey) {
  try {
    kestrel::json::parse("{\"a\": 1,, \"b\": 2}", "flight/report.json");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("flight/report.json: invalid JSON at byte 9"), std::string::npos) << e.what();
  }
  try {
    kestrel::json::read_file("/nonexistent/report.json");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/report.json: cannot open");
  }
  const Json j = kestrel::json::parse(R"({"flight": {"collisions": 2, "goal_reached": "yes"}})", "test");
  EXPECT_EQ(kestrel::json::at<int>(j, "/flight/collisions"), 2);
  try {
    kestrel::json::at<int>(j, "/flight/time_s");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "/flight/time_s: missing");
  }
  try {
    kestrel::json::at<bool>(j, "/flight/goal_reached");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/flight/goal_reached: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("boolean"), std::string::npos) << e.what();
  }
}

TEST(Json, PercentilesKeepTheirKeysInOrder) {
  kestrel::Percentiles p;
  p.p50 = 1.23456;
  p.p99 = 2.0;
  p.max = 3.00049;
  p.mean = std::nan("");
  p.count = 7;
  EXPECT_EQ(kestrel::json::to_text(kestrel::json::percentiles(p, 3, "samples"), -1),
            "{\"p50\":1.235,\"p99\":2.0,\"max\":3.0,\"mean\":null,\"samples\":7}\n");
}
