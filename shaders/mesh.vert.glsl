#version 330 core
// Shaded surfaces (the character and the widget spheres). With u_skinned the character is
// deformed by linear blend skinning on the GPU: p' = sum_k w_k M_{j_k} p, the same as the CPU
// path (core/skin/skinning.cpp), with up to four influences per vertex. With u_dual_quaternion
// too, u_joints holds per joint a unit dual quaternion instead (column 0 the real part, column 1
// the dual part, x y z w), blended as the CPU's skin_dual_quaternion does: each flipped to the
// first influence's hemisphere, summed by weight, normalised, then p' = R p + t.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in uvec4 a_joints;
layout(location = 3) in vec4 a_weights;
layout(location = 4) in float a_heat;  // weight of the selected joint, or -1 for none
layout(location = 5) in vec2 a_uv;     // glTF TEXCOORD_0: (0,0) at the image's top left
uniform mat4 u_view_proj;
uniform mat4 u_model;
uniform bool u_skinned;
uniform bool u_dual_quaternion;
layout(std140) uniform Joints { mat4 u_joints[256]; };
out vec3 v_normal;
out vec3 v_world;
out float v_heat;
out vec2 v_uv;

vec4 quat_mul(vec4 a, vec4 b) { return vec4(a.w * b.xyz + b.w * a.xyz + cross(a.xyz, b.xyz), a.w * b.w - dot(a.xyz, b.xyz)); }
vec3 quat_rotate(vec4 q, vec3 v) { return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v); }

void main() {
    vec3 position = a_position, normal = a_normal;
    if (u_skinned) {
        float total = dot(a_weights, vec4(1.0));
        vec4 w = total > 0.0 ? a_weights / total : vec4(1.0, 0.0, 0.0, 0.0);
        if (u_dual_quaternion) {
            vec4 first = u_joints[a_joints.x][0];
            vec4 real = w.x * first, dual = w.x * u_joints[a_joints.x][1];
            for (int k = 1; k < 4; ++k) {
                mat4 d = u_joints[a_joints[k]];
                float s = dot(d[0], first) < 0.0 ? -w[k] : w[k];  // shortest path
                real += s * d[0];
                dual += s * d[1];
            }
            float len = length(real);
            real /= len;
            dual /= len;
            vec3 t = 2.0 * quat_mul(dual, vec4(-real.xyz, real.w)).xyz;
            position = quat_rotate(real, a_position) + t;
            normal = quat_rotate(real, a_normal);
        } else {
            mat4 skin = w.x * u_joints[a_joints.x] + w.y * u_joints[a_joints.y] + w.z * u_joints[a_joints.z] + w.w * u_joints[a_joints.w];
            position = vec3(skin * vec4(a_position, 1.0));
            normal = mat3(skin) * a_normal;
        }
    }
    vec4 world = u_model * vec4(position, 1.0);
    v_world = world.xyz;
    v_normal = mat3(u_model) * normal;
    v_heat = a_heat;
    v_uv = a_uv;
    gl_Position = u_view_proj * world;
}
