#pragma once
// Command-line names of enums: a {name, value} table, parsed with a usage error that lists the
// names.
#include "util/Errors.hpp"

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace illum {

template <class E, std::size_t N>
using EnumNames = std::array<std::pair<const char*, E>, N>;

template <class E, std::size_t N>
E parseEnum(const EnumNames<E, N>& names, const std::string& value, const char* option) {
  std::string all;
  for (const auto& [name, e] : names) {
    if (value == name) return e;
    all += std::string(all.empty() ? "" : "|") + name;
  }
  throw UsageError(std::string(option) + " must be " + all + ", not " + excerpt(value));
}

template <class E, std::size_t N>
const char* nameOf(const EnumNames<E, N>& names, E e) {
  for (const auto& [name, v] : names)
    if (v == e) return name;
  return "?";
}

template <class E, std::size_t N>
std::vector<std::string> namesOf(const EnumNames<E, N>& names) {
  std::vector<std::string> out;
  for (const auto& entry : names) out.push_back(entry.first);
  return out;
}

}  // namespace illum
