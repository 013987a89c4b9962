#version 330 core
// Two-sided headlight shading: a key light from the eye plus a soft sky fill, so the shape
// reads from every angle without a light rig. A heat value in 0..1 replaces the surface
// colour by a blue-to-red ramp (the selected joint's weights).
//
// Colour spaces: u_color (the flat mesh and widget colour) is a display (sRGB) value, as it
// always was. A material's albedo is linear: its factor (glTF defines it linear) times its
// texture, an sRGB texture that the hardware decodes to linear when sampled. The albedo is
// encoded to sRGB here, because the framebuffer is a plain 8-bit one written as display values
// (GL_FRAMEBUFFER_SRGB stays off); a texel seen head-on at full light so shows as itself, and
// the light scales the display value as it scales u_color (for a 2.2 power law that is the same
// as lighting the linear albedo with the light raised to 2.2).
in vec3 v_normal;
in vec3 v_world;
in float v_heat;
in vec2 v_uv;
uniform vec3 u_eye;
uniform vec4 u_color;          // rgb: flat display colour; a: opacity (x-ray)
uniform bool u_material;       // draw the material below instead of u_color.rgb
uniform vec4 u_factor;         // the material's base colour factor, linear
uniform bool u_textured;       // the material has a base-colour texture
uniform sampler2D u_base_color;
out vec4 frag_color;
vec3 heat_ramp(float t) {
    return clamp(vec3(1.5 * t - 0.25, 1.0 - 2.0 * abs(t - 0.5), 1.25 - 1.5 * t), 0.0, 1.0) * 0.9 + 0.05;
}
// The sRGB transfer function (IEC 61966-2-1), linear to display.
vec3 srgb_encode(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}
vec3 surface_color() {
    if (v_heat >= 0.0) return heat_ramp(clamp(v_heat, 0.0, 1.0));
    if (!u_material) return u_color.rgb;
    vec3 albedo = u_factor.rgb;
    if (u_textured) albedo *= texture(u_base_color, v_uv).rgb;
    return srgb_encode(albedo);
}
void main() {
    vec3 n = normalize(v_normal);
    vec3 to_eye = normalize(u_eye - v_world);
    if (dot(n, to_eye) < 0.0) n = -n;
    float key = max(dot(n, to_eye), 0.0);
    float sky = 0.5 + 0.5 * n.y;
    frag_color = vec4(surface_color() * (0.25 + 0.6 * key + 0.2 * sky), v_heat >= 0.0 ? 1.0 : u_color.a);
}
