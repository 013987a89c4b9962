#include "core/io/text_scan.h"

#include "core/base/input_error.h"

#include <charconv>
#include <cmath>
#include <limits>

namespace rs {

namespace {
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

std::string shown(std::string_view token) {  // a token as quoted in a message: short, printable
    std::string out;
    for (char c : token.substr(0, 24)) out += (c >= 32 && c < 127) ? c : '?';
    if (token.size() > 24) out += "...";
    return "'" + out + "'";
}
}  // namespace

std::string_view pop_token(std::string_view& s) {
    size_t b = 0;
    while (b < s.size() && is_space(s[b])) ++b;
    size_t e = b;
    while (e < s.size() && !is_space(s[e])) ++e;
    const std::string_view token = s.substr(b, e - b);
    s.remove_prefix(e);
    return token;
}

bool TextScan::next_line(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    line_ = pos_line_;
    const size_t end = text_.find('\n', pos_);
    const size_t stop = end == std::string_view::npos ? text_.size() : end;
    line = text_.substr(pos_, stop - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end == std::string_view::npos ? text_.size() : end + 1;
    if (end != std::string_view::npos) ++pos_line_;
    return true;
}

std::string_view TextScan::next_token() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
        if (text_[pos_] == '\n') ++pos_line_;
        ++pos_;
    }
    line_ = pos_line_;
    const size_t b = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return text_.substr(b, pos_ - b);
}

void TextScan::fail(const std::string& problem) const {
    throw InputError(path_, "line " + std::to_string(line_) + ": " + problem);
}

float TextScan::to_float(std::string_view token, const char* what) const {
    if (token.empty()) fail(std::string(what) + " is missing");
    const char* b = token.data();
    if (*b == '+') ++b;  // from_chars takes no '+', files do
    double v = 0.0;
    const auto [end, ec] = std::from_chars(b, token.data() + token.size(), v);
    if (ec == std::errc::invalid_argument || end != token.data() + token.size())
        fail(std::string(what) + " " + shown(token) + " is not a number");
    if (ec == std::errc::result_out_of_range || !std::isfinite(v) || std::fabs(v) > std::numeric_limits<float>::max())
        fail(std::string(what) + " " + shown(token) + " is NaN or infinite, or too large for a float");
    return float(v);
}

int64_t TextScan::to_int(std::string_view token, int64_t lo, int64_t hi, const char* what) const {
    if (token.empty()) fail(std::string(what) + " is missing");
    const char* b = token.data();
    if (*b == '+') ++b;
    int64_t v = 0;
    const auto [end, ec] = std::from_chars(b, token.data() + token.size(), v);
    if (ec == std::errc::invalid_argument || end != token.data() + token.size())
        fail(std::string(what) + " " + shown(token) + " is not an integer");
    if (ec == std::errc::result_out_of_range || v < lo || v > hi)
        fail(std::string(what) + " " + shown(token) + " is out of range (" + std::to_string(lo) + " to " + std::to_string(hi) + ")");
    return v;
}

}  // namespace rs
