#include "seatpan/app/cli_options.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <optional>
#include <string>

namespace seatpan::app {

namespace {

bool in(Group g, std::initializer_list<Group> groups) {
  return std::find(groups.begin(), groups.end(), g) != groups.end();
}

// The value of a numeric field by key (pair options set two of them).
void set_number(JobSpec& s, std::string_view key, double v) {
  for_each_field([&](const auto& row) {
    if constexpr (std::is_same_v<std::decay_t<decltype(row.of(s))>, double>)
      if (row.key == key) row.at(s) = v;
  });
}
double get_number(const JobSpec& s, std::string_view key) {
  double v = 0.0;
  for_each_field([&](const auto& row) {
    if constexpr (std::is_same_v<std::decay_t<decltype(row.of(s))>, double>)
      if (row.key == key) v = row.of(s);
  });
  return v;
}

// The whole text as a number, else nothing.
std::optional<double> number_of(std::string_view text) {
  double v = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (error != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return v;
}

template <class T>
CLI::Option* add(CLI::App& cmd, JobSpec& spec, const Field<T>& row) {
  const std::string flags(row.flags), help(row.help);
  if constexpr (Choice<T>) {
    // Checked by name here (the message names the field as validate() would); typed from then on.
    CLI::Validator names(
        [key = row.key](std::string& v) -> std::string {
          return parse<T>(v)
                     ? std::string()
                     : fmt::format("invalid field '{}': '{}' is not one of {}", key, v, name_list<T>());
        },
        name_list<T>("|"));
    return cmd
        .add_option_function<std::string>(
            flags, [&spec, &row](const std::string& v) { row.at(spec) = *parse<T>(v); }, help)
        ->check(names)
        ->default_str(std::string(name(row.of(spec))));
  } else if constexpr (Field<T>::optional_number) {
    // A number (its limits are validate()'s), or "none" for unset (what the row's `unset` says: no
    // backrest, the data file's value), which also overrides a job file's value.
    CLI::Validator number_or_none(
        [key = row.key](std::string& v) -> std::string {
          return v == "none" || number_of(v)
                     ? std::string()
                     : fmt::format("invalid field '{}': '{}' is neither a number nor none", key, v);
        },
        "");
    return cmd
        .add_option_function<std::string>(
            flags,
            [&spec, &row](const std::string& v) { row.at(spec) = v == "none" ? std::nullopt : number_of(v); },
            help)
        ->check(number_or_none)
        ->type_name("FLOAT|none")
        ->default_str("none: " + std::string(row.unset));
  } else {
    return cmd.add_option(flags, row.at(spec), help)->capture_default_str();
  }
}

}  // namespace

JobOptions::JobOptions(CLI::App& cmd, JobSpec& spec, std::initializer_list<Group> groups) : spec_(&spec) {
  for_each_field([&](const auto& row) {
    if (row.flags.empty() || !in(row.group, groups)) return;
    options_.emplace_back(row.key, add(cmd, spec, row));
  });
  for (const auto& p : kPairOptions) {
    if (!in(p.group, groups)) continue;
    auto* o =
        cmd.add_option_function<std::vector<double>>(
               std::string(p.flag),
               [&spec, &p](const std::vector<double>& v) {
                 set_number(spec, p.first, v.at(0));
                 set_number(spec, p.second, v.at(1));
               },
               fmt::format("{} {}", p.value_names, p.help))
            ->delimiter(',')
            ->expected(2)
            ->default_str(fmt::format("{:g},{:g}", get_number(spec, p.first), get_number(spec, p.second)));
    options_.emplace_back(p.first, o);
    options_.emplace_back(p.second, o);
  }
  // A preset next to a custom body would be ignored: refuse the pair.
  auto* occupant = cmd.get_option_no_throw("--occupant");
  for (const char* body : {"--body-mass", "--stature"})
    if (auto* b = cmd.get_option_no_throw(body); occupant && b) occupant->excludes(b);
}

bool JobOptions::given(std::string_view key) const {
  return std::any_of(options_.begin(), options_.end(),
                     [&](const auto& o) { return o.first == key && o.second->count() > 0; });
}

void JobOptions::override_fields(JobSpec& base) const {
  for_each_field([&](const auto& row) {
    if (given(row.key)) row.at(base) = row.of(*spec_);
  });
}

}  // namespace seatpan::app
