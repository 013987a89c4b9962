// Bad input is reported as one line naming the file and the problem: "FILE: problem".
#pragma once
#include <stdexcept>
#include <string>

namespace rs {

class InputError : public std::runtime_error {
public:
    InputError(const std::string& file, const std::string& problem)
        : std::runtime_error(file + ": " + problem) {}
};

}  // namespace rs
