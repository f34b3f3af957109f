// FLL names of the description's enumerations, and lookups by name.
#include "fuzzygait/fuzzy/engine.hpp"

#include <array>
#include <utility>

namespace fuzzygait::fuzzy {
namespace {

template <typename E, std::size_t N>
using NameTable = std::array<std::pair<E, std::string_view>, N>;

constexpr NameTable<TermType, 21> kTermNames{{
    {TermType::Bell, "Bell"}, {TermType::Binary, "Binary"}, {TermType::Concave, "Concave"},
    {TermType::Constant, "Constant"}, {TermType::Cosine, "Cosine"}, {TermType::Discrete, "Discrete"},
    {TermType::Function, "Function"}, {TermType::Gaussian, "Gaussian"},
    {TermType::GaussianProduct, "GaussianProduct"}, {TermType::Linear, "Linear"},
    {TermType::PiShape, "PiShape"}, {TermType::Ramp, "Ramp"}, {TermType::Rectangle, "Rectangle"},
    {TermType::SShape, "SShape"}, {TermType::Sigmoid, "Sigmoid"},
    {TermType::SigmoidDifference, "SigmoidDifference"}, {TermType::SigmoidProduct, "SigmoidProduct"},
    {TermType::Spike, "Spike"}, {TermType::Trapezoid, "Trapezoid"}, {TermType::Triangle, "Triangle"},
    {TermType::ZShape, "ZShape"},
}};

constexpr NameTable<TNorm, 8> kTNormNames{{
    {TNorm::None, "none"}, {TNorm::Minimum, "Minimum"}, {TNorm::AlgebraicProduct, "AlgebraicProduct"},
    {TNorm::BoundedDifference, "BoundedDifference"}, {TNorm::DrasticProduct, "DrasticProduct"},
    {TNorm::EinsteinProduct, "EinsteinProduct"}, {TNorm::HamacherProduct, "HamacherProduct"},
    {TNorm::NilpotentMinimum, "NilpotentMinimum"},
}};

constexpr NameTable<SNorm, 10> kSNormNames{{
    {SNorm::None, "none"}, {SNorm::Maximum, "Maximum"}, {SNorm::AlgebraicSum, "AlgebraicSum"},
    {SNorm::BoundedSum, "BoundedSum"}, {SNorm::DrasticSum, "DrasticSum"}, {SNorm::EinsteinSum, "EinsteinSum"},
    {SNorm::HamacherSum, "HamacherSum"}, {SNorm::NilpotentMaximum, "NilpotentMaximum"},
    {SNorm::NormalizedSum, "NormalizedSum"}, {SNorm::UnboundedSum, "UnboundedSum"},
}};

constexpr NameTable<DefuzzifierType, 8> kDefuzzifierNames{{
    {DefuzzifierType::None, "none"}, {DefuzzifierType::Centroid, "Centroid"},
    {DefuzzifierType::Bisector, "Bisector"}, {DefuzzifierType::MeanOfMaximum, "MeanOfMaximum"},
    {DefuzzifierType::SmallestOfMaximum, "SmallestOfMaximum"},
    {DefuzzifierType::LargestOfMaximum, "LargestOfMaximum"},
    {DefuzzifierType::WeightedAverage, "WeightedAverage"}, {DefuzzifierType::WeightedSum, "WeightedSum"},
}};

constexpr NameTable<WeightedType, 3> kWeightedNames{{
    {WeightedType::Automatic, "Automatic"}, {WeightedType::TakagiSugeno, "TakagiSugeno"},
    {WeightedType::Tsukamoto, "Tsukamoto"},
}};

constexpr NameTable<Hedge, 6> kHedgeNames{{
    {Hedge::Any, "any"}, {Hedge::Not, "not"}, {Hedge::Seldom, "seldom"}, {Hedge::Somewhat, "somewhat"},
    {Hedge::Very, "very"}, {Hedge::Extremely, "extremely"},
}};

constexpr NameTable<ActivationType, 8> kActivationNames{{
    {ActivationType::None, "none"}, {ActivationType::General, "General"}, {ActivationType::First, "First"},
    {ActivationType::Last, "Last"}, {ActivationType::Highest, "Highest"}, {ActivationType::Lowest, "Lowest"},
    {ActivationType::Proportional, "Proportional"}, {ActivationType::Threshold, "Threshold"},
}};

constexpr NameTable<Comparison, 6> kComparisonNames{{
    {Comparison::LessThan, "<"}, {Comparison::LessThanOrEqualTo, "<="}, {Comparison::EqualTo, "=="},
    {Comparison::NotEqualTo, "!="}, {Comparison::GreaterThanOrEqualTo, ">="}, {Comparison::GreaterThan, ">"},
}};

template <typename E, std::size_t N>
std::string_view name_of(const NameTable<E, N>& table, E value) {
  for (const auto& [key, name] : table)
    if (key == value) return name;
  return "?";
}

template <typename E, std::size_t N>
std::optional<E> value_of(const NameTable<E, N>& table, std::string_view name) {
  for (const auto& [key, spelled] : table)
    if (spelled == name) return key;
  return std::nullopt;
}

template <typename V>
std::optional<std::size_t> index_by_name(const std::vector<V>& items, std::string_view name) {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return i;
  return std::nullopt;
}

}  // namespace

std::optional<std::size_t> Variable::term_index(std::string_view term_name) const {
  return index_by_name(terms, term_name);
}
std::optional<std::size_t> Engine::input_index(std::string_view variable_name) const {
  return index_by_name(inputs, variable_name);
}
std::optional<std::size_t> Engine::output_index(std::string_view variable_name) const {
  return index_by_name(outputs, variable_name);
}

std::string_view to_string(TermType type) { return name_of(kTermNames, type); }
std::string_view to_string(TNorm norm) { return name_of(kTNormNames, norm); }
std::string_view to_string(SNorm norm) { return name_of(kSNormNames, norm); }
std::string_view to_string(DefuzzifierType type) { return name_of(kDefuzzifierNames, type); }
std::string_view to_string(WeightedType type) { return name_of(kWeightedNames, type); }
std::string_view to_string(Hedge hedge) { return name_of(kHedgeNames, hedge); }
std::string_view to_string(ActivationType type) { return name_of(kActivationNames, type); }
std::string_view to_string(Comparison comparison) { return name_of(kComparisonNames, comparison); }

std::optional<TermType> term_type_from_string(std::string_view name) { return value_of(kTermNames, name); }
std::optional<TNorm> t_norm_from_string(std::string_view name) { return value_of(kTNormNames, name); }
std::optional<SNorm> s_norm_from_string(std::string_view name) { return value_of(kSNormNames, name); }
std::optional<DefuzzifierType> defuzzifier_from_string(std::string_view name) {
  return value_of(kDefuzzifierNames, name);
}
std::optional<WeightedType> weighted_type_from_string(std::string_view name) {
  return value_of(kWeightedNames, name);
}
std::optional<Hedge> hedge_from_string(std::string_view name) { return value_of(kHedgeNames, name); }
std::optional<ActivationType> activation_from_string(std::string_view name) {
  return value_of(kActivationNames, name);
}
std::optional<Comparison> comparison_from_string(std::string_view name) {
  return value_of(kComparisonNames, name);
}

std::optional<std::size_t> parameter_count(TermType type) {
  switch (type) {
    case TermType::Constant: return 1;
    case TermType::Binary: case TermType::Concave: case TermType::Cosine: case TermType::Gaussian:
    case TermType::Ramp: case TermType::Rectangle: case TermType::SShape: case TermType::Sigmoid:
    case TermType::Spike: case TermType::ZShape: return 2;
    case TermType::Bell: case TermType::Triangle: return 3;
    case TermType::GaussianProduct: case TermType::PiShape: case TermType::SigmoidDifference:
    case TermType::SigmoidProduct: case TermType::Trapezoid: return 4;
    case TermType::Function: return 0;
    case TermType::Discrete: case TermType::Linear: return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace fuzzygait::fuzzy
