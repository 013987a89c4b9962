#version 330 core
// Two-sided headlight shading: a key light from the eye plus a soft sky fill, so the shape
// reads from every angle without a light rig. A heat value in 0..1 replaces the surface
// colour by a blue-to-red ramp (the selected joint's weights).
in vec3 v_normal;
in vec3 v_world;
in float v_heat;
uniform vec3 u_eye;
uniform vec4 u_color;
out vec4 frag_color;
vec3 heat_ramp(float t) {
    return clamp(vec3(1.5 * t - 0.25, 1.0 - 2.0 * abs(t - 0.5), 1.25 - 1.5 * t), 0.0, 1.0) * 0.9 + 0.05;
}
void main() {
    vec3 n = normalize(v_normal);
    vec3 to_eye = normalize(u_eye - v_world);
    if (dot(n, to_eye) < 0.0) n = -n;
    float key = max(dot(n, to_eye), 0.0);
    float sky = 0.5 + 0.5 * n.y;
    vec3 base = v_heat >= 0.0 ? heat_ramp(clamp(v_heat, 0.0, 1.0)) : u_color.rgb;
    frag_color = vec4(base * (0.25 + 0.6 * key + 0.2 * sky), v_heat >= 0.0 ? 1.0 : u_color.a);
}
