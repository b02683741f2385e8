#include "seatpan/comfort/excitation_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace seatpan::comfort {
namespace {

struct Column {
  std::string name;                                   // lower case
  std::vector<std::pair<std::string, double>> units;  // accepted spelling (no spaces) -> SI factor
};

struct Row {
  int line;
  double x, y;
};

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    out.push_back(trim(std::string_view(line).substr(start, comma - start)));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

std::string expected_header(const Column& a, const Column& b) {
  return fmt::format("'{} [{}], {} [{}]'", a.name, a.units.front().first, b.name, b.units.front().first);
}

// "name [unit]" -> the SI factor of the unit, or a refusal naming what was expected.
double parse_header_field(const std::string& field, const Column& col, int index, const std::string& where) {
  const auto open = field.find('['), close = field.rfind(']');
  if (open == std::string::npos || close == std::string::npos || close < open ||
      trim(field.substr(close + 1)) != "")
    throw std::runtime_error(
        fmt::format("{}: header column {} '{}' is not of the form 'name [unit]' ('{} [{}]')", where, index,
                    field, col.name, col.units.front().first));
  std::string name = trim(field.substr(0, open));
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
  std::string unit;
  for (char c : field.substr(open + 1, close - open - 1))
    if (!std::isspace(static_cast<unsigned char>(c))) unit += c;
  if (name != col.name)
    throw std::runtime_error(
        fmt::format("{}: header column {} is '{}', expected '{}'", where, index, name, col.name));
  for (const auto& [spelling, factor] : col.units)
    if (unit == spelling) return factor;
  std::string accepted;
  for (const auto& u : col.units) accepted += (accepted.empty() ? "" : ", ") + u.first;
  throw std::runtime_error(
      fmt::format("{}: unit '{}' of column '{}' is not one of: {}", where, unit, col.name, accepted));
}

double parse_number(const std::string& field, const std::string& where, const std::string& column) {
  double v = 0.0;
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, v);
  if (field.empty() || ec != std::errc() || ptr != end)
    throw std::runtime_error(fmt::format("{}: {} '{}' is not a number", where, column, field));
  if (!std::isfinite(v))
    throw std::runtime_error(fmt::format("{}: {} is {} (must be finite)", where, column, field));
  return v;
}

// The rows of a two-column file with increasing, unrepeated abscissae, scaled to SI.
std::vector<Row> read_two_columns(const std::string& path, const Column& xcol, const Column& ycol) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open the file", path));
  std::string line;
  int number = 0;
  bool have_header = false;
  double xscale = 1, yscale = 1;
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    const std::string where = fmt::format("{}:{}", path, number);
    const auto fields = split(t);
    if (!have_header) {
      if (fields.size() != 2)
        throw std::runtime_error(fmt::format("{}: the header must have 2 columns, {}; got '{}'", where,
                                             expected_header(xcol, ycol), t));
      if (!fields[0].empty() && (std::isdigit(static_cast<unsigned char>(fields[0].front())) ||
                                 fields[0].front() == '-' || fields[0].front() == '.'))
        throw std::runtime_error(
            fmt::format("{}: no header line; the first line must name the columns and units, {}", where,
                        expected_header(xcol, ycol)));
      xscale = parse_header_field(fields[0], xcol, 1, where);
      yscale = parse_header_field(fields[1], ycol, 2, where);
      have_header = true;
      continue;
    }
    if (fields.size() != 2)
      throw std::runtime_error(
          fmt::format("{}: expected 2 comma-separated values, got {}", where, fields.size()));
    Row r{number, xscale * parse_number(fields[0], where, xcol.name),
          yscale * parse_number(fields[1], where, ycol.name)};
    // A finite value in g (or g^2/Hz) can overflow once scaled to SI (1e307 g^2/Hz -> inf).
    if (!std::isfinite(r.y))
      throw std::runtime_error(
          fmt::format("{}: {} {} overflows when converted to SI units", where, ycol.name, fields[1]));
    if (!rows.empty() && r.x == rows.back().x)
      throw std::runtime_error(
          fmt::format("{}: {} {} repeats line {}", where, xcol.name, fields[0], rows.back().line));
    if (!rows.empty() && r.x < rows.back().x)
      throw std::runtime_error(
          fmt::format("{}: {} {} is below the {} of line {}: rows must be sorted by increasing {}", where,
                      xcol.name, fields[0], rows.back().x / xscale, rows.back().line, xcol.name));
    rows.push_back(r);
  }
  if (!have_header)
    throw std::runtime_error(fmt::format("{}: the file is empty; expected the header {} and data rows", path,
                                         expected_header(xcol, ycol)));
  return rows;
}

}  // namespace

Psd read_psd_csv(const std::string& path) {
  const Column f{"frequency", {{"Hz", 1.0}}};
  const Column g{"psd", {{"(m/s^2)^2/Hz", 1.0}, {"g^2/Hz", kStandardGravity * kStandardGravity}}};
  const auto rows = read_two_columns(path, f, g);
  if (rows.size() < 2)
    throw std::runtime_error(
        fmt::format("{}: too short: a PSD needs at least 2 rows, found {}", path, rows.size()));
  Psd psd;
  for (const Row& r : rows) {
    if (r.x < 0)
      throw std::runtime_error(fmt::format("{}:{}: frequency {} Hz is negative", path, r.line, r.x));
    if (r.y < 0) throw std::runtime_error(fmt::format("{}:{}: PSD {} is negative", path, r.line, r.y));
    psd.frequency_hz.push_back(r.x);
    psd.density.push_back(r.y);
  }
  return psd;
}

TimeHistory read_time_history_csv(const std::string& path) {
  const Column t{"time", {{"s", 1.0}}};
  const Column a{"acceleration", {{"m/s^2", 1.0}, {"g", kStandardGravity}}};
  const auto rows = read_two_columns(path, t, a);
  if (rows.size() < 2)
    throw std::runtime_error(
        fmt::format("{}: too short: a time history needs at least 2 samples, found {}", path, rows.size()));
  const double dt = (rows.back().x - rows.front().x) / static_cast<double>(rows.size() - 1);
  // Finite times can still span more than a double holds (-1e308 .. 1e308): no sample interval exists.
  if (!std::isfinite(dt))
    throw std::runtime_error(fmt::format("{}: the times span {} .. {} s, too wide for a sample interval",
                                         path, rows.front().x, rows.back().x));
  TimeHistory th{dt, {}};
  const double duration = dt * static_cast<double>(rows.size());  // each sample stands for one step
  if (duration < 1.0)
    throw std::runtime_error(fmt::format(
        "{}: too short: {:.4g} s of signal; at least 1 s (the MTVV's running-RMS window) is needed", path,
        duration));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i > 0 && std::abs((rows[i].x - rows[i - 1].x) - dt) > 1e-3 * dt)
      throw std::runtime_error(
          fmt::format("{}:{}: time step {} s differs from the mean step {} s by more than 0.1 %: "
                      "samples must be uniformly spaced",
                      path, rows[i].line, rows[i].x - rows[i - 1].x, dt));
    th.acceleration_ms2.push_back(rows[i].y);
  }
  return th;
}

}  // namespace seatpan::comfort
