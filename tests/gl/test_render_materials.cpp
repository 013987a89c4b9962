// Materials in the viewport: each primitive's base colour factor, its base-colour texture
// sampled with the mesh's UVs, sRGB handled (a texel seen head-on shows as itself, neither
// washed out nor darkened), the Materials toggle, and textures that cannot be decoded falling
// back to their factor with one message each. Pixels are measured against the shader's own
// lighting: light = 0.25 + 0.6 key + 0.2 sky (shaders/mesh.frag.glsl).
#include "core/geom/ray.h"
#include "core/io/mesh_load.h"
#include "render/gl_context.h"
#include "render/offscreen.h"
#include "render/texture_decode.h"
#include "support/test_support.h"

#include <GLFW/glfw3.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

using namespace rs;

namespace {

constexpr int kSize = 400;

// The sRGB transfer function, linear to display, in 0..255.
float srgb255(float linear) {
    linear = std::clamp(linear, 0.0f, 1.0f);
    return 255.0f * (linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f);
}

// The shader's light on a surface with normal n at p, seen from the eye.
float light(const glm::vec3& n, const glm::vec3& p, const glm::vec3& eye) {
    const float key = std::max(glm::dot(n, glm::normalize(eye - p)), 0.0f);
    return 0.25f + 0.6f * key + 0.2f * (0.5f + 0.5f * n.y);
}

// A square in the XY plane facing +Z (the front camera), from (x0, y0) to (x1, y1), with the
// whole texture on it: UV (0,0) at its top left, as glTF's image origin.
void add_quad(Mesh& mesh, float x0, float y0, float x1, float y1, int material) {
    const uint32_t base = uint32_t(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), {{x0, y1, 0}, {x1, y1, 0}, {x1, y0, 0}, {x0, y0, 0}});
    mesh.normals.insert(mesh.normals.end(), 4, glm::vec3(0, 0, 1));
    mesh.uvs.insert(mesh.uvs.end(), {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    const uint32_t first = uint32_t(mesh.indices.size());
    mesh.indices.insert(mesh.indices.end(), {base, base + 3, base + 2, base, base + 2, base + 1});
    mesh.primitives.push_back({first, 6, material});
}

// A 4x4 texture of distinct display colours, mid-tones among them, where a wrong colour space
// shows most: 128 would read 188 if the texture were sampled raw and encoded (washed out), or
// 55 if decoded to linear and never encoded (too dark).
Image checker() {
    Image img{4, 4, {}};
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            img.rgba.insert(img.rgba.end(), {uint8_t(30 + 60 * x), uint8_t(128), uint8_t(220 - 50 * y), 255});
    return img;
}

// Where a test keeps its picture: $RIGSTUDIO_TEST_PICTURES to look at them, else a temporary folder.
std::string picture(const std::string& name) {
    const char* dir = std::getenv("RIGSTUDIO_TEST_PICTURES");
    return (dir && *dir ? std::string(dir) : test::temp_dir()) + "/" + name;
}

std::vector<uint8_t> bytes_of(const std::string& s) { return {s.begin(), s.end()}; }

Bounds quad_bounds() { return {{-1.0f, -1.0f, -0.1f}, {1.0f, 1.0f, 0.1f}}; }

struct Fixture {
    GLFWwindow* window = create_gl_window(kSize, kSize, "materials test", false);
    Camera camera;
    DrawOptions draw;
    WidgetSet widgets;
    Fixture() {
        camera.set_view(View::Front);
        camera.frame(quad_bounds());
        draw.xray = false;
        draw.show_grid = false;
        draw.show_widgets = false;
    }
    ~Fixture() { glfwDestroyWindow(window); }
    Image render(SceneRenderer& renderer) {
        return render_offscreen(renderer, widgets, quad_bounds(), camera, kSize, kSize, draw);
    }
    // The rendered pixel under a world point.
    glm::ivec3 pixel(const Image& img, const glm::vec3& p) const {
        const glm::vec3 s = camera.project(p, kSize, kSize);
        const size_t at = (size_t(s.y) * kSize + size_t(s.x)) * 4;
        return {img.rgba[at], img.rgba[at + 1], img.rgba[at + 2]};
    }
    // The display colour `rgb` (0..255) lit at p on a front-facing quad.
    glm::vec3 lit(const glm::vec3& rgb, const glm::vec3& p) const { return rgb * light({0, 0, 1}, p, camera.eye()); }
};

// Largest channel difference.
float off_by(const glm::ivec3& got, const glm::vec3& want) {
    const glm::vec3 d = glm::abs(glm::vec3(got) - want);
    return std::max({d.x, d.y, d.z});
}

}  // namespace

TEST(RenderMaterials, TexelsShowAtTheirUvsInSrgb) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GL tests run under Xvfb (scripts/test.sh starts it)";
    Fixture f;
    Mesh mesh;
    mesh.source = "quad.glb";
    add_quad(mesh, -1, -1, 1, 1, 0);
    const Image tex = checker();
    const std::string png = encode_png(tex);
    mesh.textures.push_back({"checker", "image/png", bytes_of(png)});
    mesh.materials.push_back({"textured", glm::vec4(1.0f), 0});
    SceneRenderer renderer;
    EXPECT_TRUE(renderer.set_mesh(mesh).empty());
    const Image img = f.render(renderer);
    save_png(img, picture("materials_checker.png"));
    // Each texel's centre: UV ((x + 0.5) / 4, (y + 0.5) / 4), on the quad x = -1 + 2u, y = 1 - 2v.
    float worst = 0.0f;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            const glm::vec3 p(-1.0f + 2.0f * (x + 0.5f) / 4.0f, 1.0f - 2.0f * (y + 0.5f) / 4.0f, 0.0f);
            const uint8_t* t = &tex.rgba[(y * 4 + x) * 4];
            const glm::vec3 want = f.lit(glm::vec3(t[0], t[1], t[2]), p);
            const glm::ivec3 got = f.pixel(img, p);
            worst = std::max(worst, off_by(got, want));
            // 5 of 255: llvmpipe keeps a decoded sRGB texel as 8-bit linear, which costs up to
            // 4 in display values at the dark end (30 shows as 32); a colour-space mistake costs 60.
            EXPECT_LE(off_by(got, want), 5.0f) << "texel " << x << "," << y << ": got " << got.r << " " << got.g << " "
                                               << got.b << ", want " << want.r << " " << want.g << " " << want.b;
        }
    std::printf("texel colours: worst channel difference %.2f of 255\n", worst);
}

TEST(RenderMaterials, TwoMaterialsShowBothFactorsAndNoMaterialTheFlatColour) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GL tests run under Xvfb (scripts/test.sh starts it)";
    Fixture f;
    Mesh mesh;
    add_quad(mesh, -1.0f, -1.0f, -0.4f, 1.0f, 0);
    add_quad(mesh, -0.3f, -1.0f, 0.3f, 1.0f, 1);
    add_quad(mesh, 0.4f, -1.0f, 1.0f, 1.0f, -1);  // no material: the flat colour, as before materials
    const glm::vec4 red(0.8f, 0.1f, 0.05f, 1.0f), blue(0.05f, 0.2f, 0.9f, 1.0f);  // linear, as glTF's factors
    mesh.materials.push_back({"red", red, -1});
    mesh.materials.push_back({"blue", blue, -1});
    SceneRenderer renderer;
    EXPECT_TRUE(renderer.set_mesh(mesh).empty());
    const glm::vec3 a(-0.7f, 0.2f, 0.0f), b(0.0f, -0.3f, 0.0f), c(0.7f, 0.5f, 0.0f);
    const glm::vec3 flat = glm::vec3(f.draw.mesh_color) * 255.0f;
    auto display = [](const glm::vec4& lin) { return glm::vec3(srgb255(lin.r), srgb255(lin.g), srgb255(lin.b)); };

    const Image on = f.render(renderer);
    save_png(on, picture("materials_two.png"));
    EXPECT_LE(off_by(f.pixel(on, a), f.lit(display(red), a)), 3.0f);
    EXPECT_LE(off_by(f.pixel(on, b), f.lit(display(blue), b)), 3.0f);
    EXPECT_LE(off_by(f.pixel(on, c), f.lit(flat, c)), 3.0f);
    EXPECT_GT(f.pixel(on, a).r, 200);  // 0.8 linear is 231 in sRGB, times the light
    EXPECT_LT(f.pixel(on, a).b, 70);

    f.draw.materials = false;  // View > Materials off: every primitive the flat colour
    const Image off = f.render(renderer);
    for (const glm::vec3& p : {a, b, c}) EXPECT_LE(off_by(f.pixel(off, p), f.lit(flat, p)), 3.0f);

    f.draw.xray = true;  // x-ray: still the material's colour, now over the background
    f.draw.materials = true;
    const Image xray = f.render(renderer);
    const glm::vec3 bg = f.draw.background * 255.0f;
    const glm::vec3 want = 0.35f * f.lit(display(red), a) + 0.65f * bg;
    EXPECT_LE(off_by(f.pixel(xray, a), want), 4.0f) << f.pixel(xray, a).r << " want " << want.r;
}

TEST(RenderMaterials, TexturedXrayAndHeatMap) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GL tests run under Xvfb (scripts/test.sh starts it)";
    Fixture f;
    Mesh mesh;
    add_quad(mesh, -1, -1, 1, 1, 0);
    const Image tex = checker();
    mesh.textures.push_back({"checker", "image/png", bytes_of(encode_png(tex))});
    mesh.materials.push_back({"textured", glm::vec4(1.0f), 0});
    SceneRenderer renderer;
    renderer.set_mesh(mesh);
    const glm::vec3 p(-1.0f + 2.0f * 2.5f / 4.0f, 1.0f - 2.0f * 1.5f / 4.0f, 0.0f);  // texel (2, 1)
    const uint8_t* t = &tex.rgba[(1 * 4 + 2) * 4];
    f.draw.xray = true;
    const Image xray = f.render(renderer);
    const glm::vec3 want = 0.35f * f.lit(glm::vec3(t[0], t[1], t[2]), p) + 0.65f * f.draw.background * 255.0f;
    EXPECT_LE(off_by(f.pixel(xray, p), want), 4.0f) << f.pixel(xray, p).r << " want " << want.r;
    // The weight heat map replaces the texture: weight 1 everywhere is the ramp's red end.
    renderer.set_heat(std::vector<float>(mesh.positions.size(), 1.0f));
    f.draw.xray = false;
    const Image heat = f.render(renderer);
    const glm::vec3 ramp(0.95f * 255.0f, 0.05f * 255.0f, 0.05f * 255.0f);  // heat_ramp(1)
    EXPECT_LE(off_by(f.pixel(heat, p), f.lit(ramp, p)), 3.0f) << f.pixel(heat, p).r << " " << f.pixel(heat, p).g;
}

// Skinned, the texture goes with the surface: the quad moved 0.3 to the right by its one joint
// on the GPU, or by new vertices from the CPU (the dual-quaternion path), shows each texel
// 0.3 to the right of where it was.
TEST(RenderMaterials, TheTextureFollowsGpuAndCpuSkinning) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GL tests run under Xvfb (scripts/test.sh starts it)";
    Fixture f;
    f.camera.distance *= 1.5f;  // room for the moved quad
    Mesh mesh;
    add_quad(mesh, -0.6f, -0.6f, 0.6f, 0.6f, 0);
    const Image tex = checker();
    mesh.textures.push_back({"checker", "image/png", bytes_of(encode_png(tex))});
    mesh.materials.push_back({"textured", glm::vec4(1.0f), 0});
    SkinWeights weights;
    weights.bones.assign(mesh.positions.size() * 4, 0);
    weights.weights.assign(mesh.positions.size() * 4, 0.0f);
    for (size_t v = 0; v < mesh.positions.size(); ++v) weights.weights[v * 4] = 1.0f;  // all on joint 0
    SceneRenderer renderer;
    renderer.set_mesh(mesh);
    renderer.set_skin(weights);
    const glm::vec3 move(0.3f, 0.0f, 0.0f);
    const std::vector<glm::mat4> skin = {glm::translate(glm::mat4(1.0f), move)};
    f.draw.skin_matrices = &skin;
    const Image gpu = f.render(renderer);
    f.draw.skin_matrices = nullptr;
    std::vector<glm::vec3> moved = mesh.positions;
    for (glm::vec3& p : moved) p += move;
    renderer.set_vertices(moved, mesh.normals);
    const Image cpu = f.render(renderer);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            const glm::vec3 p = move + glm::vec3(-0.6f + 1.2f * (x + 0.5f) / 4.0f, 0.6f - 1.2f * (y + 0.5f) / 4.0f, 0.0f);
            const uint8_t* t = &tex.rgba[(y * 4 + x) * 4];
            const glm::vec3 want = f.lit(glm::vec3(t[0], t[1], t[2]), p);
            EXPECT_LE(off_by(f.pixel(gpu, p), want), 5.0f) << "GPU, texel " << x << "," << y;
            EXPECT_LE(off_by(f.pixel(cpu, p), want), 5.0f) << "CPU, texel " << x << "," << y;
        }
}

TEST(RenderMaterials, BadTexturesFallBackToTheirFactorWithOneMessageEach) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GL tests run under Xvfb (scripts/test.sh starts it)";
    Fixture f;
    const std::string png = encode_png(checker());
    std::string huge = png;  // the IHDR chunk claims 100000 x 4 pixels (width at byte 16, big-endian)
    huge[16] = 0, huge[17] = 0x01, huge[18] = char(0x86), huge[19] = char(0xA0);
    const std::string truncated = png.substr(0, 40);  // a valid header, the pixel data cut off
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"no bytes", ""}, {"not an image", "this is not a PNG file at all"}, {"huge", huge}, {"truncated", truncated}};
    Mesh mesh;
    mesh.source = "broken.glb";
    for (size_t i = 0; i < cases.size(); ++i) {
        const float x0 = -1.0f + 0.5f * float(i);
        add_quad(mesh, x0, -1.0f, x0 + 0.45f, 1.0f, int(i));
        mesh.textures.push_back({cases[i].first, "image/png", bytes_of(cases[i].second)});
        mesh.materials.push_back({cases[i].first, glm::vec4(0.1f, 0.6f, 0.2f, 1.0f), int(i)});
    }
    SceneRenderer renderer;
    const std::vector<std::string> problems = renderer.set_mesh(mesh);
    ASSERT_EQ(problems.size(), cases.size());
    EXPECT_NE(problems[0].find("broken.glb: texture 0 'no bytes' has no image data"), std::string::npos) << problems[0];
    EXPECT_NE(problems[1].find("texture 1 'not an image' cannot be decoded"), std::string::npos) << problems[1];
    EXPECT_NE(problems[2].find("is 100000x4 pixels, more than"), std::string::npos) << problems[2];
    EXPECT_NE(problems[3].find("texture 3 'truncated' cannot be decoded"), std::string::npos) << problems[3];
    for (const std::string& p : problems) EXPECT_NE(p.find("show their colour alone"), std::string::npos) << p;
    const Image img = f.render(renderer);
    save_png(img, picture("materials_fallback.png"));
    const glm::vec3 green(srgb255(0.1f), srgb255(0.6f), srgb255(0.2f));
    for (size_t i = 0; i < cases.size(); ++i) {
        const glm::vec3 p(-1.0f + 0.5f * float(i) + 0.22f, 0.0f, 0.0f);
        EXPECT_LE(off_by(f.pixel(img, p), f.lit(green, p)), 3.0f) << cases[i].first;
    }
    EXPECT_TRUE(renderer.set_mesh(Mesh{}).empty());  // a new mesh: the old problems are not repeated
}

TEST(TextureDecode, RefusesWhatWouldNotFitAndKeepsRowOrder) {
    std::string problem;
    const Image tex = checker();
    const auto ok = decode_texture({"checker", "image/png", bytes_of(encode_png(tex))}, 8192, problem);
    ASSERT_TRUE(ok.has_value()) << problem;
    EXPECT_EQ(ok->width, 4);
    EXPECT_EQ(ok->height, 4);
    EXPECT_EQ(ok->rgba, tex.rgba);  // top row first, as in the file
    EXPECT_FALSE(decode_texture({"checker", "image/png", bytes_of(encode_png(tex))}, 3, problem).has_value());
    EXPECT_EQ(problem, "is 4x4 pixels, more than 3 on a side");
}

namespace {

// The texture's mean over the 5x5 texels around uv (wrapping, as GL_REPEAT), and whether they
// are nearly uniform there (every channel within 6 of each other), so that filtering and
// mip-mapping cannot change the colour the screen shows.
bool uniform_texels(const DecodedTexture& t, glm::vec2 uv, glm::vec3& mean) {
    const int cx = int(std::floor((uv.x - std::floor(uv.x)) * t.width));
    const int cy = int(std::floor((uv.y - std::floor(uv.y)) * t.height));
    glm::vec3 lo(255.0f), hi(0.0f), sum(0.0f);
    for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
            const int x = ((cx + dx) % t.width + t.width) % t.width, y = ((cy + dy) % t.height + t.height) % t.height;
            const uint8_t* p = &t.rgba[(size_t(y) * t.width + x) * 4];
            const glm::vec3 c(p[0], p[1], p[2]);
            lo = glm::min(lo, c), hi = glm::max(hi, c), sum += c;
        }
    mean = sum / 25.0f;
    const glm::vec3 range = hi - lo;
    return std::max({range.x, range.y, range.z}) <= 6.0f;
}

float srgb_decode(float display255) {
    const float c = display255 / 255.0f;
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

}  // namespace

// CesiumMan's body texture, seen from the front: at the centre of every visible, camera-facing
// triangle over an even patch of texture, the pixel is the texel (times the material's factor,
// in linear) times the light. With Materials off, the same pixels are the flat grey.
TEST(RenderMaterials, CesiumManShowsItsTextureAtItsUvs) {
    RS_REQUIRE_SHARED_ASSET(path, "CesiumMan.glb");
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GL tests run under Xvfb (scripts/test.sh starts it)";
    const Mesh mesh = load_mesh(path);
    ASSERT_EQ(mesh.uvs.size(), mesh.positions.size());
    ASSERT_FALSE(mesh.primitives.empty());
    const int material = mesh.primitives[0].material;
    ASSERT_GE(material, 0);
    const Material& m = mesh.materials[material];
    ASSERT_GE(m.base_color_texture, 0);
    std::string problem;
    const auto tex = decode_texture(mesh.textures[m.base_color_texture], 8192, problem);
    ASSERT_TRUE(tex.has_value()) << problem;

    const int size = 800;
    GLFWwindow* window = create_gl_window(size, size, "materials test", false);
    {
        const Bounds bounds = compute_bounds(mesh);
        Camera camera;
        camera.set_view(View::Front);
        camera.frame(bounds);
        DrawOptions draw;
        draw.xray = false;
        draw.show_grid = false;
        draw.show_widgets = false;
        SceneRenderer renderer;
        EXPECT_TRUE(renderer.set_mesh(mesh).empty());
        const Image on = render_offscreen(renderer, WidgetSet{}, bounds, camera, size, size, draw);
        save_png(on, picture("materials_cesium.png"));
        draw.materials = false;
        const Image off = render_offscreen(renderer, WidgetSet{}, bounds, camera, size, size, draw);
        const glm::vec3 to_eye = glm::normalize(camera.eye() - camera.target);  // orthographic: one direction
        auto at = [&](const Image& img, const glm::vec3& s) {
            const size_t i = (size_t(s.y) * size + size_t(s.x)) * 4;
            return glm::ivec3(img.rgba[i], img.rgba[i + 1], img.rgba[i + 2]);
        };
        int checked = 0, textured = 0, flat = 0;
        for (const Primitive& prim : mesh.primitives) {
            if (prim.material != material) continue;
            for (uint32_t k = prim.first_index; k + 2 < prim.first_index + prim.index_count; k += 3) {
                const uint32_t a = mesh.indices[k], b = mesh.indices[k + 1], c = mesh.indices[k + 2];
                const glm::vec3 p = (mesh.positions[a] + mesh.positions[b] + mesh.positions[c]) / 3.0f;
                const glm::vec3 n = glm::normalize(mesh.normals[a] + mesh.normals[b] + mesh.normals[c]);
                const glm::vec3 sa = camera.project(mesh.positions[a], size, size), sb = camera.project(mesh.positions[b], size, size),
                                sc = camera.project(mesh.positions[c], size, size);
                const float area = 0.5f * std::abs((sb.x - sa.x) * (sc.y - sa.y) - (sc.x - sa.x) * (sb.y - sa.y));
                glm::vec3 texel;
                if (glm::dot(n, to_eye) < 0.9f || area < 30.0f ||
                    !uniform_texels(*tex, (mesh.uvs[a] + mesh.uvs[b] + mesh.uvs[c]) / 3.0f, texel))
                    continue;
                if (!ray_hits(mesh, Ray{p + to_eye * 1e-4f, to_eye}).empty()) continue;  // hidden behind another part
                const glm::vec3 display(srgb255(m.base_color.r * srgb_decode(texel.r)), srgb255(m.base_color.g * srgb_decode(texel.g)),
                                        srgb255(m.base_color.b * srgb_decode(texel.b)));
                const float l = light(n, p, camera.eye());
                const glm::vec3 s = camera.project(p, size, size);
                ++checked;
                textured += off_by(at(on, s), display * l) <= 8.0f;
                flat += off_by(at(off, s), glm::vec3(draw.mesh_color) * 255.0f * l) <= 3.0f;
            }
        }
        std::printf("CesiumMan: %d triangles checked, %d show their texel, %d the flat grey with Materials off\n", checked,
                    textured, flat);
        EXPECT_GE(checked, 30);
        EXPECT_GE(textured, checked * 9 / 10);
        EXPECT_GE(flat, checked * 9 / 10);
    }
    glfwDestroyWindow(window);
}
