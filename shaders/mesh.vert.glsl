#version 330 core
// Shaded surfaces (the character and the widget spheres). With u_skinned the character is
// deformed by linear blend skinning on the GPU: p' = sum_k w_k M_{j_k} p, the same as the CPU
// path (core/skin/skinning.cpp), with up to four influences per vertex.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in uvec4 a_joints;
layout(location = 3) in vec4 a_weights;
layout(location = 4) in float a_heat;  // weight of the selected joint, or -1 for none
layout(location = 5) in vec2 a_uv;     // glTF TEXCOORD_0: (0,0) at the image's top left
uniform mat4 u_view_proj;
uniform mat4 u_model;
uniform bool u_skinned;
layout(std140) uniform Joints { mat4 u_joints[256]; };
out vec3 v_normal;
out vec3 v_world;
out float v_heat;
out vec2 v_uv;
void main() {
    mat4 skin = mat4(1.0);
    if (u_skinned) {
        float total = dot(a_weights, vec4(1.0));
        vec4 w = total > 0.0 ? a_weights / total : vec4(1.0, 0.0, 0.0, 0.0);
        skin = w.x * u_joints[a_joints.x] + w.y * u_joints[a_joints.y] + w.z * u_joints[a_joints.z] + w.w * u_joints[a_joints.w];
    }
    vec4 world = u_model * skin * vec4(a_position, 1.0);
    v_world = world.xyz;
    v_normal = mat3(u_model) * mat3(skin) * a_normal;
    v_heat = a_heat;
    v_uv = a_uv;
    gl_Position = u_view_proj * world;
}
