#pragma once
// The names fuzzylite 6's FCL gives operators and defuzzifiers: the standard's abbreviations (MIN, ASUM,
// COG...), what fuzzylite adds (BDIF, NMAX, COGSS...), and its class names where it has no abbreviation
// (UnboundedSum). Shared by fcl_reader.cpp and fcl_writer.cpp so that they cannot disagree.
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "fuzzygait/fuzzy/engine.hpp"

namespace fuzzygait::fuzzy::fcl {

template <typename T>
struct Name {
  T value;
  std::string_view fcl;
};

inline constexpr std::array kTNorms{
    Name<TNorm>{TNorm::Minimum, "MIN"},
    Name<TNorm>{TNorm::AlgebraicProduct, "PROD"},
    Name<TNorm>{TNorm::BoundedDifference, "BDIF"},
    Name<TNorm>{TNorm::DrasticProduct, "DPROD"},
    Name<TNorm>{TNorm::EinsteinProduct, "EPROD"},
    Name<TNorm>{TNorm::HamacherProduct, "HPROD"},
    Name<TNorm>{TNorm::NilpotentMinimum, "NMIN"},
};

inline constexpr std::array kSNorms{
    Name<SNorm>{SNorm::Maximum, "MAX"},
    Name<SNorm>{SNorm::AlgebraicSum, "ASUM"},
    Name<SNorm>{SNorm::BoundedSum, "BSUM"},
    Name<SNorm>{SNorm::DrasticSum, "DSUM"},
    Name<SNorm>{SNorm::EinsteinSum, "ESUM"},
    Name<SNorm>{SNorm::HamacherSum, "HSUM"},
    Name<SNorm>{SNorm::NilpotentMaximum, "NMAX"},
    Name<SNorm>{SNorm::NormalizedSum, "NSUM"},
    Name<SNorm>{SNorm::UnboundedSum, "UnboundedSum"},
};

// COG centre of gravity, COA centre of area, MM mean of maxima, LM / RM the leftmost / rightmost maximum,
// COGS centre of gravity of singletons (a weighted average), COGSS its unnormalized sum.
inline constexpr std::array kDefuzzifiers{
    Name<DefuzzifierType>{DefuzzifierType::Centroid, "COG"},
    Name<DefuzzifierType>{DefuzzifierType::Bisector, "COA"},
    Name<DefuzzifierType>{DefuzzifierType::MeanOfMaximum, "MM"},
    Name<DefuzzifierType>{DefuzzifierType::SmallestOfMaximum, "LM"},
    Name<DefuzzifierType>{DefuzzifierType::LargestOfMaximum, "RM"},
    Name<DefuzzifierType>{DefuzzifierType::WeightedAverage, "COGS"},
    Name<DefuzzifierType>{DefuzzifierType::WeightedSum, "COGSS"},
};

// The FCL name of a value; "NONE" for the enumeration's None.
template <typename T, std::size_t N>
std::string_view name_of(const std::array<Name<T>, N>& names, T value) {
  for (const auto& n : names)
    if (n.value == value) return n.fcl;
  return "NONE";
}

// An FCL name, NONE, or the FLL (class) name fuzzylite also reads; nullopt for anything else. Case matters,
// as in fuzzylite.
template <typename T, std::size_t N, typename FromFll>
std::optional<T> value_of(const std::array<Name<T>, N>& names, std::string_view text, FromFll from_fll) {
  if (text == "NONE") return T{};
  for (const auto& n : names)
    if (n.fcl == text) return n.value;
  if (text == "none") return std::nullopt;
  return from_fll(text);
}

template <typename T, std::size_t N>
std::string names_list(const std::array<Name<T>, N>& names) {
  std::string out;
  for (const auto& n : names) out.append(out.empty() ? "" : ", ").append(n.fcl);
  return out + " or NONE";
}

}  // namespace fuzzygait::fuzzy::fcl
