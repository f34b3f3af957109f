#pragma once
// The network view of a fuzzy engine, and back: which controllers can be trained, and how the trained
// parameters return to the same engine (names, rules and everything else unchanged).
#include <span>
#include <string>
#include <string_view>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/fuzzy/engine.hpp"
#include "fuzzygait/learn/network.hpp"

namespace fuzzygait::learn {

// Accepts a Takagi-Sugeno engine (one output variable, WeightedAverage, Constant or Linear output terms)
// or an additive Mamdani one (Centroid, UnboundedSum aggregation, AlgebraicProduct implication, output
// terms Triangle, Trapezoid or Rectangle inside the output range: the network learns their centroids and
// moves them as a whole); one rule block whose rules join propositions on input variables with `and`
// (AlgebraicProduct), without hedges. Input terms Bell, Gaussian, Triangle and Trapezoid are learned, other
// shapes (Ramp, Sigmoid, ...) stay fixed; lock-range inputs are clamped as fuzzylite clamps them. Anything else is reported, every problem
// with file:line and the reason the network cannot model it. file_name only names the engine in messages.
Result<NetworkDescription> network_from_engine(const fuzzy::Engine& engine, std::string_view file_name);

// A Takagi-Sugeno engine (FLL text) for a network of Linear or Constant consequents, as a starting point
// to train: input j is named input_names[j] with terms mf1, mf2, ...; consequent k is term r<k+1> of the
// output; rule i reads `if x is mf.. and y is mf.. then output is r..`. Numbers at full precision.
std::string takagi_sugeno_fll(const NetworkDescription& network, std::string_view engine_name,
                              std::span<const std::string> input_names, std::string_view output_name,
                              double output_minimum, double output_maximum);

// Copies the network's parameters into the engine it was made from: input-term shapes, Takagi-Sugeno
// coefficients, additive-Mamdani terms shifted onto their learned centroids.
void write_parameters(const Network& network, fuzzy::Engine& engine);

}  // namespace fuzzygait::learn
