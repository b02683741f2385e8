#pragma once
// The enumerated options of a job, each with the one list of its names. The names are what the command
// lines, the job file and the DDS request carry; everywhere inside the program the options are typed.
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

#include <nlohmann/json.hpp>

namespace seatpan::app {

enum class Model { fe, lumped7, kim4 };
enum class Mesh { coarse, standard, fine };  // standard is called "default" by every interface
enum class Occupant { f05, m50, m95 };
enum class SeatContact { rigid, tissue, cushion };
enum class Calibration { none, seated };

// The names of an enumeration's values, in the order of its enumerators.
template <class E>
struct Names;
template <>
struct Names<Model> {
  static constexpr std::array<std::string_view, 3> values{"fe", "lumped7", "kim4"};
};
template <>
struct Names<Mesh> {
  static constexpr std::array<std::string_view, 3> values{"coarse", "default", "fine"};
};
template <>
struct Names<Occupant> {
  static constexpr std::array<std::string_view, 3> values{"f05", "m50", "m95"};
};
template <>
struct Names<SeatContact> {
  static constexpr std::array<std::string_view, 3> values{"rigid", "tissue", "cushion"};
};
template <>
struct Names<Calibration> {
  static constexpr std::array<std::string_view, 2> values{"none", "seated"};
};

template <class E>
concept Choice = std::is_enum_v<E> && requires {
  Names<E>::values;
};

template <Choice E>
constexpr std::string_view name(E e) {
  return Names<E>::values.at(static_cast<std::size_t>(e));
}

template <Choice E>
constexpr std::optional<E> parse(std::string_view text) {
  for (std::size_t i = 0; i < Names<E>::values.size(); ++i)
    if (Names<E>::values[i] == text) return static_cast<E>(i);
  return std::nullopt;
}

// "fe, lumped7, kim4" (messages) or "fe | lumped7 | kim4" (help texts).
template <Choice E>
std::string name_list(std::string_view separator = ", ") {
  std::string s;
  for (const auto n : Names<E>::values) s += (s.empty() ? "" : std::string(separator)) + std::string(n);
  return s;
}

// JSON: the name. An unknown name is std::invalid_argument listing the valid ones (the codec adds the key).
template <Choice E>
void to_json(nlohmann::json& j, E e) {
  j = std::string(name(e));
}
template <Choice E>
void from_json(const nlohmann::json& j, E& e) {
  if (!j.is_string()) throw std::invalid_argument("must be one of " + name_list<E>() + " (a string)");
  const auto v = parse<E>(j.get_ref<const std::string&>());
  if (!v) throw std::invalid_argument("'" + j.get<std::string>() + "' is not one of " + name_list<E>());
  e = *v;
}

}  // namespace seatpan::app
