#include "core/export/fbx_objects.h"

#include <cmath>

namespace rs {

FbxRecord& FbxObjects::add(const std::string& type, const std::string& name, const std::string& cls, const std::string& subclass,
                           int64_t* id) {
    const int64_t mine = next_id_++;
    if (id) *id = mine;
    ++counts_[type];
    return objects_.add(FbxRecord(type).i64(mine).str(fbx_object_name(name, cls)).str(subclass));
}

void FbxObjects::connect(int64_t child, int64_t parent) { connections_.add(FbxRecord("C").str("OO").i64(child).i64(parent)); }

void FbxObjects::connect(int64_t child, int64_t parent, const std::string& property) {
    connections_.add(FbxRecord("C").str("OP").i64(child).i64(parent).str(property));
}

namespace {

FbxRecord& p(FbxRecord& props, const std::string& name, const std::string& type, const std::string& label, const std::string& flags) {
    return props.add(FbxRecord("P").str(name).str(type).str(label).str(flags));
}

}  // namespace

FbxRecord& fbx_p_int(FbxRecord& props, const std::string& name, int32_t v) { return p(props, name, "int", "Integer", "").i32(v); }
FbxRecord& fbx_p_enum(FbxRecord& props, const std::string& name, int32_t v) { return p(props, name, "enum", "", "").i32(v); }
FbxRecord& fbx_p_double(FbxRecord& props, const std::string& name, double v) { return p(props, name, "double", "Number", "").f64(v); }
FbxRecord& fbx_p_string(FbxRecord& props, const std::string& name, const std::string& v) { return p(props, name, "KString", "", "").str(v); }
FbxRecord& fbx_p_time(FbxRecord& props, const std::string& name, int64_t v) { return p(props, name, "KTime", "Time", "").i64(v); }
FbxRecord& fbx_p_color(FbxRecord& props, const std::string& name, glm::dvec3 v) {
    return p(props, name, "Color", "", "A").f64(v.x).f64(v.y).f64(v.z);
}
FbxRecord& fbx_p_number(FbxRecord& props, const std::string& name, double v) { return p(props, name, "Number", "", "A").f64(v); }
FbxRecord& fbx_p_vector(FbxRecord& props, const std::string& type, glm::dvec3 v) {
    return p(props, type, type, "", "A").f64(v.x).f64(v.y).f64(v.z);
}

glm::dvec3 fbx_euler_xyz_degrees(const glm::dquat& q) {
    // With R = Rz(c) Ry(b) Rx(a): R[row 2] = (-sin b, sin a cos b, cos a cos b) and
    // R[col 0] = (cos b cos c, cos b sin c, -sin b); glm indexes m[column][row].
    const glm::dmat3 m = glm::mat3_cast(glm::normalize(q));
    const double cos_b = std::hypot(m[0][0], m[0][1]);
    double a, b, c;
    if (cos_b > 1e-9) {
        a = std::atan2(m[1][2], m[2][2]);
        b = std::atan2(-m[0][2], cos_b);
        c = std::atan2(m[0][1], m[0][0]);
    } else {  // b = +-90 degrees: only a - c (or a + c) is defined; c = 0, and R[1][1] = cos a, R[1][2] = -sin a
        a = std::atan2(-m[2][1], m[1][1]);
        b = std::atan2(-m[0][2], cos_b);
        c = 0.0;
    }
    return glm::degrees(glm::dvec3(a, b, c));
}

std::vector<double> fbx_matrix(const glm::dmat4& m) {
    std::vector<double> out;
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row) out.push_back(m[col][row]);
    return out;
}

}  // namespace rs
