#include "sim/weather/wind_series_csv.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "core/units.h"

namespace brisa {
namespace {

// The diagnostics of a text that must not parse, one "line key rule" each.
std::vector<Diagnostic> errors_of(const std::string& text) {
  try {
    parse_wind_csv(text, "w.csv", false);
  } catch (const InputError& e) {
    return e.diagnostics();
  }
  ADD_FAILURE() << "parsed:\n" << text;
  return {};
}

bool has(const std::vector<Diagnostic>& ds, int line, const std::string& key, const std::string& rule_part) {
  for (const auto& d : ds)
    if (d.file == "w.csv" && d.line == line && d.key == key && d.rule.find(rule_part) != std::string::npos) return true;
  return false;
}

TEST(WindCsv, BrisaColumnsInAnyOrderInKnots) {
  const WindSeries s = parse_wind_csv(
      "# a comment\n\ngust_kn,speed_kn,time_s,from_deg\n,10,0,270\n15,12,60,280\r\n", "w.csv", false);
  ASSERT_EQ(s.records.size(), 2u);
  EXPECT_EQ(s.source, "w.csv");
  EXPECT_NEAR(s.records[0].speed_mps, kn2mps(10.0), 1e-12);
  EXPECT_EQ(s.records[0].gust_mps, -1.0);  // empty cell: not reported
  EXPECT_NEAR(s.records[1].gust_mps, kn2mps(15.0), 1e-12);
  EXPECT_NEAR(s.records[1].from_rad, deg2rad(280.0), 1e-12);
  EXPECT_EQ(s.records[1].t_s, 60.0);
  EXPECT_FALSE(s.loop);
}

TEST(WindCsv, MetresPerSecondAndLoopPeriod) {
  const WindSeries s = parse_wind_csv("time_s,from_deg,speed_mps,gust_mps\n0,0,5,8\n10,90,6,\n30,180,7,9\n", "w", true);
  EXPECT_EQ(s.records[2].speed_mps, 7.0);
  EXPECT_EQ(s.records[2].gust_mps, 9.0);
  EXPECT_TRUE(s.loop);
  EXPECT_EQ(s.period_s, 50.0);  // 30 + the last interval 20
}

TEST(WindCsv, ExampleFileLoads) {
  const WindSeries s = load_wind_csv(BRISA_DATA_DIR "/wind/example.csv", false);
  ASSERT_EQ(s.records.size(), 13u);
  EXPECT_EQ(s.records.back().t_s, 7200.0);
  EXPECT_GT(s.records.back().speed_mps, s.records.front().speed_mps);  // freshening
  EXPECT_GT(s.records.back().from_rad, s.records.front().from_rad);    // veering
}

TEST(WindCsv, ColumnErrorsNameTheHeaderLine) {
  const auto ds = errors_of("# c\ntime_s,speed_kn,speed_mps,wind\n");
  EXPECT_TRUE(has(ds, 2, "wind", "unknown column"));
  EXPECT_TRUE(has(ds, 2, "speed_mps", "one of"));
  EXPECT_TRUE(has(ds, 2, "from_deg", "missing column"));
  EXPECT_TRUE(has(errors_of("time_s,time_s,from_deg,speed_kn\n0,0,0,0\n"), 1, "time_s", "duplicate"));
}

TEST(WindCsv, ValueErrorsCarryFileLineColumnAndValue) {
  const auto ds = errors_of(
      "time_s,from_deg,speed_kn,gust_kn\n"
      "0,10,5,\n"        // 2 ok
      "60,abc,5,\n"      // 3
      "120,10,-1,\n"     // 4
      "120,10,5,\n"      // 5 ok
      "100,10,5,\n"      // 6 earlier than line 5
      "180,400,5,x\n"    // 7
      "240,10\n"         // 8
      "1e308,10,5,\n"    // 9 past 1e10 s (its rule was ">= 0")
      "300,10,2e300,\n"  // 10 past any wind (the run diverged)
      "360,10,5,195\n"); // 11 a gust past 194 kn too
  EXPECT_TRUE(has(ds, 3, "from_deg", "finite number"));
  EXPECT_TRUE(has(ds, 4, "speed_kn", "must be in [0, 194]"));
  EXPECT_TRUE(has(ds, 6, "time_s", "previous time_s (line 5)"));
  EXPECT_TRUE(has(ds, 7, "from_deg", "must be in [0, 360]"));
  EXPECT_TRUE(has(ds, 7, "gust_kn", "finite number"));
  EXPECT_TRUE(has(ds, 8, "", "cells"));
  EXPECT_TRUE(has(ds, 9, "time_s", "must be in [-1e+10, 1e+10]"));
  EXPECT_TRUE(has(ds, 10, "speed_kn", "must be in [0, 194]"));
  EXPECT_TRUE(has(ds, 11, "gust_kn", "must be in [0, 194]"));
  EXPECT_EQ(ds.size(), 9u);
  EXPECT_EQ(ds[0].value, "abc");
  EXPECT_EQ(ds[0].to_string(), "w.csv:3: from_deg = abc: must be a finite number");
}

TEST(WindCsv, NoRowsIsAnError) {
  EXPECT_TRUE(has(errors_of("time_s,from_deg,speed_kn\n"), 1, "", "no wind rows"));
  EXPECT_TRUE(has(errors_of("# only a comment\n"), 0, "", "no header"));
  EXPECT_THROW(load_wind_csv("/nonexistent/wind.csv", false), InputError);
}

// ---- METAR (IEM ASOS layout) ----------------------------------------------

const char* kFixture = BRISA_DATA_DIR "/../tests/data/wind/sbrj_metar_fixture.csv";

TEST(WindCsvMetar, FixtureKeepsTheUsableRows) {
  const WindSeries s = load_wind_csv(kFixture, false);
  // kept: 12:00, 13:00 (second row), 15:00 (first of two), 16:00, 23:00 calm, 00:30
  ASSERT_EQ(s.records.size(), 6u);
  const double t[] = {0, 3600, 10800, 14400, 39600, 45000};  // across midnight UTC
  for (int i = 0; i < 6; ++i) EXPECT_EQ(s.records[i].t_s, t[i]) << i;
  EXPECT_EQ(s.records[4].speed_mps, 0.0);  // calm kept
  EXPECT_EQ(s.records[0].gust_mps, -1.0);  // M
}

TEST(WindCsvMetar, FixtureReplaysSpeedAndDirection) {
  const WindSeries s = load_wind_csv(kFixture, false);
  const WindAt third = s.at(10800.0);  // 15:00, 18012G22KT
  EXPECT_NEAR(third.from_rad, deg2rad(180.0), 1e-12);
  EXPECT_NEAR(third.speed_mps, kn2mps(12.0), 1e-12);
  EXPECT_NEAR(third.gust_mps, kn2mps(22.0), 1e-12);
  const WindAt mid = s.at(12600.0);  // halfway to 16:00, 20011G20KT
  EXPECT_NEAR(mid.from_rad, deg2rad(190.0), 1e-12);
  EXPECT_NEAR(mid.speed_mps, kn2mps(11.5), 1e-12);
  EXPECT_NEAR(mid.gust_mps, kn2mps(21.0), 1e-12);
  const WindAt early = s.at(7200.0);  // halfway 13:00 -> 15:00, the first has no gust
  EXPECT_NEAR(early.from_rad, deg2rad(175.0), 1e-12);
  EXPECT_NEAR(early.speed_mps, kn2mps(11.0), 1e-12);
  EXPECT_EQ(early.gust_mps, -1.0);
}

TEST(WindCsvMetar, CalendarArithmetic) {
  const WindSeries s = parse_wind_csv(
      "station,valid,drct,sknt,gust\n"
      "SBGL,2023-12-31 23:00,90,5,M\n"
      "SBGL,2024-01-01 01:00,90,5,M\n"
      "SBGL,2024-02-28 23:00,90,5,M\n"
      "SBGL,2024-03-01T00:00:30,90,5,M\n",
      "m.csv", false);
  ASSERT_EQ(s.records.size(), 4u);
  EXPECT_EQ(s.records[1].t_s, 7200.0);
  EXPECT_EQ(s.records[3].t_s - s.records[2].t_s, 25 * 3600.0 + 30.0);  // 2024 is a leap year
  EXPECT_EQ(s.records[2].t_s, (31 + 28) * 86400.0);  // Dec 31 -> Feb 28, 23:00 both
}

TEST(WindCsvMetar, Errors) {
  const auto ds = errors_of(
      "station,valid,drct,sknt,gust\n"
      "SBRJ,2023-01-05 12:00,160,8,M\n"    // 2
      "SBRJ,2023-02-30 12:00,160,8,M\n"    // 3 no such day
      "SBRJ,2023-01-05 11:00,160,8,M\n"    // 4 earlier
      "SBRJ,2023-01-05 13:00,abc,8,M\n"    // 5
      "SBRJ,2023-01-05 14:00,160,8,-3\n"   // 6
      "SBGL,2023-01-05 15:00,160,8,M\n");  // 7 another station
  EXPECT_TRUE(has(ds, 3, "valid", "YYYY-MM-DD HH:MM"));
  EXPECT_TRUE(has(ds, 4, "valid", "previous kept row (line 2)"));
  EXPECT_TRUE(has(ds, 5, "drct", "finite number"));
  EXPECT_TRUE(has(ds, 6, "gust", "must be in [0, 194]"));
  EXPECT_TRUE(has(ds, 7, "station", "one station"));
  EXPECT_TRUE(has(errors_of("station,valid,drct\n"), 1, "sknt", "missing column"));
  EXPECT_TRUE(has(errors_of("station,valid,drct,sknt\nSBRJ,2023-01-05 12:00,VRB,2\nSBRJ,2023-01-05 13:00,M,M\n"), 3, "",
                  "no usable rows"));
}

}  // namespace
}  // namespace brisa
