#include "core/base/names.h"

namespace rs {

namespace {
const char* kind_suffix(NodeKind kind) {
    switch (kind) {
        case NodeKind::Widget: return "_wdg";
        case NodeKind::Joint: return "_jnt";
        case NodeKind::Control: return "_ctrl";
    }
    return "";
}
}  // namespace

const char* side_name(Side side) {
    switch (side) {
        case Side::Left: return "L";
        case Side::Right: return "R";
        case Side::Center: return "C";
    }
    return "C";
}

std::string make_name(Side side, const std::string& part, NodeKind kind) {
    return std::string(side_name(side)) + "_" + part + kind_suffix(kind);
}

std::optional<NameParts> parse_name(const std::string& name) {
    if (name.size() < 3 || name[1] != '_') return std::nullopt;
    NameParts parts;
    switch (name[0]) {
        case 'L': parts.side = Side::Left; break;
        case 'R': parts.side = Side::Right; break;
        case 'C': parts.side = Side::Center; break;
        default: return std::nullopt;
    }
    for (NodeKind kind : {NodeKind::Widget, NodeKind::Joint, NodeKind::Control}) {
        const std::string suffix = kind_suffix(kind);
        if (name.size() > 2 + suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
            parts.kind = kind;
            parts.part = name.substr(2, name.size() - 2 - suffix.size());
            return parts;
        }
    }
    return std::nullopt;
}

std::string mirror_name(const std::string& name) {
    if (name.size() < 2 || name[1] != '_') return name;
    if (name[0] == 'L') return "R" + name.substr(1);
    if (name[0] == 'R') return "L" + name.substr(1);
    return name;
}

std::string with_kind(const std::string& name, NodeKind kind) {
    const auto parts = parse_name(name);
    if (!parts) return name;
    return make_name(parts->side, parts->part, kind);
}

std::string name_part(const std::string& name) {
    const auto parts = parse_name(name);
    return parts ? parts->part : name;
}

}  // namespace rs
