#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "seatpan/comfort/excitation.hpp"
#include "seatpan/comfort/excitation_files.hpp"

namespace seatpan::comfort {
namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "comfort_" + name;
  std::ofstream(path) << text;
  return path;
}

// The refusal's message must name the file (and the line where there is one) and contain `expected`.
template <class Read>
void expect_refused(Read read, const std::string& name, const std::string& text, const std::string& where,
                    const std::string& expected) {
  const std::string path = write(name, text);
  try {
    read(path);
    ADD_FAILURE() << name << ": accepted";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(path + where, 0), 0u) << name << ": " << m;
    EXPECT_NE(m.find(expected), std::string::npos) << name << ": " << m;
  }
}

const std::string kPsdHeader = "frequency [Hz], psd [(m/s^2)^2/Hz]\n";
const std::string kTimeHeader = "time [s], acceleration [m/s^2]\n";

TEST(ExcitationFiles, ReadsAPsdWithCommentsAndEitherUnit) {
  const auto p = read_psd_csv(
      write("ok.csv", "# measured on a bus floor\n\n" + kPsdHeader + "0.5, 0.01\n1,0.02\n  80 , 0\n"));
  ASSERT_EQ(p.frequency_hz.size(), 3u);
  EXPECT_DOUBLE_EQ(p.frequency_hz[2], 80.0);
  EXPECT_DOUBLE_EQ(p.density[1], 0.02);
  const auto g = read_psd_csv(write("okg.csv", "Frequency [ Hz ], PSD [g^2/Hz]\n1, 1\n2, 2\n"));
  EXPECT_DOUBLE_EQ(g.density[0], 9.80665 * 9.80665);
}

TEST(ExcitationFiles, ReadsAUniformTimeHistoryInGOrSi) {
  std::string text = "time [s], acceleration [g]\n";
  for (int i = 0; i <= 200; ++i) text += std::to_string(i * 0.01) + ", 0.5\n";
  const auto th = read_time_history_csv(write("okt.csv", text));
  EXPECT_NEAR(th.dt_s, 0.01, 1e-12);
  ASSERT_EQ(th.acceleration_ms2.size(), 201u);
  EXPECT_DOUBLE_EQ(th.acceleration_ms2[7], 0.5 * 9.80665);
}

TEST(ExcitationFiles, RefusesEveryBadPsdFileNamingFileAndLine) {
  const auto read = [](const std::string& p) { return read_psd_csv(p); };
  expect_refused(read, "missing.csv", "", ":", "empty");
  expect_refused(read, "noheader.csv", "0.5, 0.01\n1, 0.02\n", ":1:", "no header");
  expect_refused(read, "units.csv", "frequency [Hz], psd [(m/s)^2/Hz]\n1, 1\n2, 1\n",
                 ":1:", "unit '(m/s)^2/Hz' of column 'psd' is not one of: (m/s^2)^2/Hz, g^2/Hz");
  expect_refused(read, "nounit.csv", "frequency, psd\n1, 1\n2, 1\n", ":1:", "'name [unit]'");
  expect_refused(read, "name.csv", "time [s], psd [g^2/Hz]\n1, 1\n2, 1\n", ":1:", "expected 'frequency'");
  expect_refused(read, "unsorted.csv", kPsdHeader + "1, 1\n3, 1\n2, 1\n", ":4:", "rows must be sorted");
  expect_refused(read, "duplicate.csv", kPsdHeader + "1, 1\n2, 1\n2, 1\n", ":4:", "repeats line 3");
  expect_refused(read, "negative.csv", kPsdHeader + "1, 1\n2, -0.1\n", ":3:", "PSD -0.1 is negative");
  expect_refused(read, "negf.csv", kPsdHeader + "-1, 1\n2, 0.1\n", ":2:", "is negative");
  expect_refused(read, "nan.csv", kPsdHeader + "1, 1\n2, nan\n", ":3:", "must be finite");
  expect_refused(read, "inf.csv", kPsdHeader + "1, inf\n2, 1\n", ":2:", "must be finite");
  expect_refused(read, "text.csv", kPsdHeader + "1, 1\n2, 1e\n", ":3:", "'1e' is not a number");
  expect_refused(read, "columns.csv", kPsdHeader + "1, 1, 3\n",
                 ":2:", "expected 2 comma-separated values, got 3");
  expect_refused(read, "short.csv", kPsdHeader + "1, 1\n", ":",
                 "too short: a PSD needs at least 2 rows, found 1");
  // 1e307 g^2/Hz is inf in SI (also tests/fuzz/corpus/fuzz_psd_csv/regress_scaled_overflow).
  expect_refused(read, "overflow_g2.csv", "frequency [Hz], psd [g^2/Hz]\n1, 1e307\n2, 1\n",
                 ":2:", "overflows when converted to SI units");
  EXPECT_THROW(read_psd_csv(testing::TempDir() + "comfort_does_not_exist.csv"), std::runtime_error);
}

TEST(ExcitationFiles, RefusesEveryBadTimeHistoryNamingFileAndLine) {
  const auto read = [](const std::string& p) { return read_time_history_csv(p); };
  expect_refused(read, "t_units.csv", "time [ms], acceleration [m/s^2]\n0, 1\n",
                 ":1:", "unit 'ms' of column 'time'");
  expect_refused(read, "t_accel.csv", "time [s], acceleration [m/s2]\n0, 1\n",
                 ":1:", "unit 'm/s2' of column 'acceleration' is not one of: m/s^2, g");
  expect_refused(read, "t_unsorted.csv", kTimeHeader + "0, 1\n0.5, 1\n0.25, 1\n",
                 ":4:", "rows must be sorted");
  expect_refused(read, "t_dup.csv", kTimeHeader + "0, 1\n0, 1\n", ":3:", "repeats line 2");
  expect_refused(read, "t_nan.csv", kTimeHeader + "0, 1\n0.5, NaN\n", ":3:", "must be finite");
  expect_refused(read, "t_short.csv", kTimeHeader + "0, 1\n0.25, 1\n0.5, 0\n", ":", "too short");
  expect_refused(read, "t_one.csv", kTimeHeader + "0, 1\n", ":", "at least 2 samples, found 1");
  // Finite in the file, not in SI (also tests/fuzz/corpus/fuzz_time_history_csv/regress_*).
  expect_refused(read, "t_overflow_g.csv", "time [s], acceleration [g]\n0, 1e308\n1, 1\n2, 1\n",
                 ":2:", "overflows when converted to SI units");
  expect_refused(read, "t_span.csv", kTimeHeader + "-1e308, 1\n1e308, 1\n", ":",
                 "too wide for a sample interval");
  std::string jitter = kTimeHeader;
  for (int i = 0; i <= 100; ++i) jitter += std::to_string(i * 0.02 + (i == 50 ? 0.001 : 0.0)) + ", 0\n";
  expect_refused(read, "t_jitter.csv", jitter, ":52:", "uniformly spaced");
}

TEST(ExcitationSpec, ParsesTheFourFormsAndRefusesOthers) {
  const Excitation s = parse_excitation("sine");
  ASSERT_TRUE(std::holds_alternative<SineSweep>(s.input));
  EXPECT_NEAR(std::get<SineSweep>(s.input).rms_ms2, 0.980665, 1e-12);
  const Excitation r = parse_excitation("road:c:60");
  ASSERT_TRUE(std::holds_alternative<Psd>(r.input));
  EXPECT_NE(r.description.find("class C"), std::string::npos);
  const Excitation p = parse_excitation("psd:" + write("spec.csv", kPsdHeader + "1, 1\n2, 1\n"));
  EXPECT_TRUE(std::holds_alternative<Psd>(p.input));
  for (const char* bad : {"", "sin", "psd:", "road:F:60", "road:C", "road:C:-5", "road:C:fast", "noise"})
    EXPECT_THROW(parse_excitation(bad), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace seatpan::comfort
