// The one naming scheme: side prefix (L_, R_, C_), the part, then a kind suffix
// (_jnt deform joint, _ctrl animator control, _wdg widget). "L_elbow_wdg" -> side L, part
// "elbow", kind "wdg".
#pragma once

#include <optional>
#include <string>

namespace rs {

enum class Side { Center, Left, Right };
const char* side_name(Side side);  // "C", "L", "R"

enum class NodeKind { Widget, Joint, Control };

struct NameParts {
    Side side = Side::Center;
    std::string part;  // "elbow", "tag_shoulder", "spine1"
    NodeKind kind = NodeKind::Widget;
};

std::string make_name(Side side, const std::string& part, NodeKind kind);
std::optional<NameParts> parse_name(const std::string& name);  // nullopt if not in the scheme
std::string mirror_name(const std::string& name);              // swaps L_ and R_, keeps C_
std::string with_kind(const std::string& name, NodeKind kind); // "L_elbow_wdg" -> "L_elbow_jnt"
std::string name_part(const std::string& name);                // "L_elbow_jnt" -> "elbow" (the name if not in the scheme)

}  // namespace rs
