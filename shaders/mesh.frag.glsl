#version 330 core
// Two-sided headlight shading: a key light from the eye plus a soft sky fill, so the shape
// reads from every angle without a light rig.
in vec3 v_normal;
in vec3 v_world;
uniform vec3 u_eye;
uniform vec4 u_color;
out vec4 frag_color;
void main() {
    vec3 n = normalize(v_normal);
    vec3 to_eye = normalize(u_eye - v_world);
    if (dot(n, to_eye) < 0.0) n = -n;
    float key = max(dot(n, to_eye), 0.0);
    float sky = 0.5 + 0.5 * n.y;
    vec3 color = u_color.rgb * (0.25 + 0.6 * key + 0.2 * sky);
    frag_color = vec4(color, u_color.a);
}
