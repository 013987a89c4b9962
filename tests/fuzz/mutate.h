// A deterministic mutation fuzzer's mutations: the same (input, seed) always gives the same
// output, so a failing case is reproduced from its number alone.
#pragma once
#include <cstdint>
#include <random>
#include <string>

namespace rs::fuzz {

struct Mutation {
    std::string bytes;
    std::string what;  // the mutations applied, for the failure message ("bit flips; nan for a number")
};

// One to three mutations of `input`, chosen by `seed`: bit flips, truncation, inserted,
// duplicated or deleted bytes, extreme integers (text or 32-bit binary), a number replaced by
// nan, inf, 1e300 or text; for JSON (`is_json`) also a value of the wrong type, a missing key,
// or a value nested deeply.
Mutation mutate(const std::string& input, bool is_json, uint64_t seed);

}  // namespace rs::fuzz
