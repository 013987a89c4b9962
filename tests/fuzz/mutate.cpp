#include "fuzz/mutate.h"

#include "core/base/json_util.h"

#include <nlohmann/json.hpp>

#include <cstring>
#include <vector>

namespace rs::fuzz {

namespace {

using Rng = std::mt19937_64;
using rs::json;

size_t pick(Rng& rng, size_t n) { return n ? size_t(rng() % n) : 0; }

const char* const kExtremeIntegers[] = {"0", "-1", "2147483647", "2147483648", "-2147483649", "4294967295", "4294967296",
                                        "9223372036854775807", "18446744073709551616", "999999999999999999999", "255", "256"};
const char* const kBadNumbers[] = {"nan", "-nan", "inf", "-inf", "1e300", "-1e300", "1e-320", "1e39", "text", "\"x\"", "0x10", ""};
const uint32_t kExtremeWords[] = {0u, 1u, 0x7FFFFFFFu, 0x80000000u, 0xFFFFFFFFu, 0xFFFFFFFEu, 0x00010000u, 0x40000000u};

// Where the text has a number: [begin, end) of a run of digits with its sign, '.', 'e'.
bool find_number(const std::string& s, Rng& rng, size_t& b, size_t& e) {
    for (int tries = 0; tries < 16 && !s.empty(); ++tries) {
        size_t i = pick(rng, s.size());
        if (!std::isdigit(static_cast<unsigned char>(s[i]))) continue;
        b = i, e = i;
        const auto in_number = [&](char c) { return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' || c == '-' || c == '+'; };
        while (b > 0 && in_number(s[b - 1])) --b;
        while (e < s.size() && in_number(s[e])) ++e;
        return true;
    }
    return false;
}

std::string byte_mutation(std::string s, Rng& rng, std::string& what) {
    switch (pick(rng, 9)) {
        case 0: {
            const size_t flips = 1 + pick(rng, 8);
            for (size_t k = 0; k < flips && !s.empty(); ++k) s[pick(rng, s.size())] ^= char(1 << pick(rng, 8));
            what += "bit flips";
            break;
        }
        case 1:
            s.resize(pick(rng, s.size() + 1));
            what += "truncated to " + std::to_string(s.size());
            break;
        case 2: {
            std::string bytes(1 + pick(rng, 16), '\0');
            for (char& c : bytes) c = char(rng());
            s.insert(pick(rng, s.size() + 1), bytes);
            what += "inserted bytes";
            break;
        }
        case 3: {
            const size_t b = pick(rng, s.size() + 1), n = pick(rng, std::min<size_t>(s.size() - b, 4096) + 1);
            s.insert(pick(rng, s.size() + 1), s.substr(b, n));
            what += "duplicated " + std::to_string(n) + " bytes";
            break;
        }
        case 4: {
            const size_t b = pick(rng, s.size() + 1), n = pick(rng, std::min<size_t>(s.size() - b, 256) + 1);
            s.erase(b, n);
            what += "deleted " + std::to_string(n) + " bytes";
            break;
        }
        case 5: {
            size_t b, e;
            if (!find_number(s, rng, b, e)) return byte_mutation(s, rng, what);
            s.replace(b, e - b, kExtremeIntegers[pick(rng, std::size(kExtremeIntegers))]);
            what += "extreme integer";
            break;
        }
        case 6: {
            size_t b, e;
            if (!find_number(s, rng, b, e)) return byte_mutation(s, rng, what);
            s.replace(b, e - b, kBadNumbers[pick(rng, std::size(kBadNumbers))]);
            what += "bad number";
            break;
        }
        case 7: {  // a 32-bit count, offset or length in a binary file
            if (s.size() < 4) return byte_mutation(s, rng, what);
            const uint32_t w = kExtremeWords[pick(rng, std::size(kExtremeWords))];
            std::memcpy(s.data() + (pick(rng, s.size() - 3) & ~size_t(3)), &w, 4);
            what += "extreme 32-bit word";
            break;
        }
        default: {
            const size_t at = pick(rng, s.size() + 1);
            s.insert(at, std::string(1 + pick(rng, 3), "\n\r\t \0/-#"[pick(rng, 8)]));
            what += "inserted separators";
        }
    }
    return s;
}

// Every value of a JSON document, by pointer, so one can be picked uniformly.
void collect(json& j, std::vector<json*>& out) {
    out.push_back(&j);
    if (j.is_structured())
        for (auto& child : j) collect(child, out);
}

json wrong_type(const json& v, Rng& rng) {
    const json options[] = {json(nullptr), json(42), json(-1), json(1e300), json("text"), json(true), json::array(), json::object(),
                            json::array({1, 2}), json(4294967296.0)};
    for (;;) {
        const json& w = options[pick(rng, std::size(options))];
        if (w.type() != v.type()) return w;
    }
}

std::string json_mutation(const std::string& s, Rng& rng, std::string& what) {
    if (json_nesting_depth(s) > 200) return byte_mutation(s, rng, what);  // already nested deep: keep collect() shallow
    json doc = json::parse(s, nullptr, false);
    if (doc.is_discarded()) return byte_mutation(s, rng, what);
    std::vector<json*> values;
    collect(doc, values);
    json& v = *values[pick(rng, values.size())];
    switch (pick(rng, 4)) {
        case 0:
            v = wrong_type(v, rng);
            what += "a value of the wrong type";
            break;
        case 1: {
            std::vector<json*> objects;
            for (json* p : values)
                if (p->is_object() && !p->empty()) objects.push_back(p);
            if (objects.empty()) return byte_mutation(s, rng, what);
            json& o = *objects[pick(rng, objects.size())];
            auto it = o.begin();
            std::advance(it, pick(rng, o.size()));
            what += "missing key '" + it.key() + "'";
            o.erase(it.key());
            break;
        }
        case 2: {
            const int depth = std::vector<int>{8, 100, 1000, 20000}[pick(rng, 4)];
            std::string open, close;
            for (int d = 0; d < depth; ++d) {
                open += d % 2 ? "[" : "{\"k\":";
                close = (d % 2 ? "]" : "}") + close;
            }
            what += "nested " + std::to_string(depth) + " deep";
            const std::string marker = "\"__NEST__\"";
            v = "__NEST__";
            std::string text = doc.dump();
            const size_t at = text.find(marker);
            if (at != std::string::npos) text.replace(at, marker.size(), open + "1" + close);
            return text;
        }
        default: {
            if (!v.is_number()) v = 0;
            const json extremes[] = {json(2147483648.0), json(-1), json(1e300), json(-1e300), json(4294967295u),
                                     json(9223372036854775807ll), json(1e-320), json(0.5)};
            v = extremes[pick(rng, std::size(extremes))];
            what += "extreme number";
        }
    }
    return doc.dump(pick(rng, 2) ? -1 : 2);
}

}  // namespace

Mutation mutate(const std::string& input, bool is_json, uint64_t seed) {
    Rng rng(seed);
    Mutation m{input, ""};
    const size_t count = 1 + pick(rng, 3);
    for (size_t k = 0; k < count; ++k) {
        if (k) m.what += "; ";
        m.bytes = is_json && pick(rng, 2) ? json_mutation(m.bytes, rng, m.what) : byte_mutation(m.bytes, rng, m.what);
    }
    return m;
}

}  // namespace rs::fuzz
