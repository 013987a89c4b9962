// Reading the text mesh formats (OBJ, ASCII PLY, OFF, ASCII STL) from bytes in memory: lines
// with their numbers, whitespace-separated tokens, and numbers checked as they are read, so that
// every problem is an InputError "FILE: line N: what". Each byte is looked at a bounded number of
// times, so reading takes time proportional to the file's size whatever it says.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

namespace rs {

class TextScan {
public:
    TextScan(std::string_view text, const std::string& path, size_t first_line = 1, size_t offset = 0)
        : text_(text), path_(path), pos_(offset), line_(first_line), pos_line_(first_line) {}

    // The next line (without its end of line, '\r' included) into `line`; false at the end.
    bool next_line(std::string_view& line);
    // The next whitespace-separated token, across lines; empty at the end of the text.
    std::string_view next_token();
    size_t line() const { return line_; }          // of the last line or token returned
    size_t offset() const { return pos_; }         // bytes consumed so far
    size_t remaining() const { return text_.size() - pos_; }

    // "FILE: line N: problem", thrown.
    [[noreturn]] void fail(const std::string& problem) const;

    // Numbers: a finite float (no NaN, no infinity, no value past float's range) and an integer
    // in [lo, hi]. `what` names the field in the message.
    float to_float(std::string_view token, const char* what) const;
    int64_t to_int(std::string_view token, int64_t lo, int64_t hi, const char* what) const;

private:
    std::string_view text_;
    const std::string& path_;
    size_t pos_ = 0;
    size_t line_ = 1;
    size_t pos_line_ = 1;  // the line pos_ is on
};

// The first whitespace-separated token of `s`, removed from it.
std::string_view pop_token(std::string_view& s);

}  // namespace rs
