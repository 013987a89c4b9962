#include "core/export/fbx_scene.h"

#include "core/export/fbx_materials.h"
#include "core/export/fbx_objects.h"
#include "core/export/fbx_takes.h"

#include <cmath>

namespace rs {

namespace {

// ---- the file's head ---------------------------------------------------------------------------
// The FBX SDK ties the footer's id (fbx_binary.cpp) to FileId and CreationTime; this fixed triple
// is one it accepts, so every export of the same content is the same bytes.
constexpr uint8_t kFileId[16] = {0x28, 0xb3, 0x2a, 0xeb, 0xb6, 0x24, 0xcc, 0xc2, 0xbf, 0xc8, 0xb0, 0x2a, 0xa9, 0x2b, 0xfc, 0xf1};
const char* const kCreationTime = "1970-01-01 10:00:00:000";
const char* const kCreator = "RigStudio " RIGSTUDIO_VERSION;

void add_head(std::vector<FbxRecord>& top) {
    FbxRecord& header = top.emplace_back("FBXHeaderExtension");
    header.add(FbxRecord("FBXHeaderVersion")).i32(1003);
    header.add(FbxRecord("FBXVersion")).i32(7400);
    header.add(FbxRecord("EncryptionType")).i32(0);
    FbxRecord& stamp = header.add(FbxRecord("CreationTimeStamp"));
    const std::pair<const char*, int> fields[] = {{"Version", 1000}, {"Year", 1970}, {"Month", 1},  {"Day", 1},
                                                  {"Hour", 10},      {"Minute", 0},  {"Second", 0}, {"Millisecond", 0}};
    for (const auto& [field, value] : fields) stamp.add(FbxRecord(field)).i32(value);
    header.add(FbxRecord("Creator")).str(kCreator);
    top.emplace_back("FileId").raw(kFileId);
    top.emplace_back("CreationTime").str(kCreationTime);
    top.emplace_back("Creator").str(kCreator);
}

// FBX's TimeMode for a frame rate (its enum), or 14, custom, with CustomFrameRate.
int32_t time_mode(double fps) {
    const std::pair<double, int32_t> modes[] = {{120, 1}, {100, 2}, {60, 3}, {50, 4}, {48, 5}, {30, 6}, {25, 10}, {24, 11}, {96, 15}, {72, 16}};
    for (const auto& [rate, mode] : modes)
        if (std::fabs(fps - rate) < 1e-9) return mode;
    return 14;
}

FbxRecord global_settings(double fps, int64_t stop) {
    FbxRecord settings("GlobalSettings");
    settings.add(FbxRecord("Version")).i32(1000);
    FbxRecord& p = settings.add(FbxRecord("Properties70"));
    // Y up, front +Z, +X across: the frame glTF and RigStudio use (and FBX's default).
    fbx_p_int(p, "UpAxis", 1);
    fbx_p_int(p, "UpAxisSign", 1);
    fbx_p_int(p, "FrontAxis", 2);
    fbx_p_int(p, "FrontAxisSign", 1);
    fbx_p_int(p, "CoordAxis", 0);
    fbx_p_int(p, "CoordAxisSign", 1);
    fbx_p_int(p, "OriginalUpAxis", 1);
    fbx_p_int(p, "OriginalUpAxisSign", 1);
    fbx_p_double(p, "UnitScaleFactor", 100.0);  // centimetres per unit: the unit is the metre
    fbx_p_double(p, "OriginalUnitScaleFactor", 100.0);
    fbx_p_enum(p, "TimeMode", time_mode(fps));
    fbx_p_time(p, "TimeSpanStart", 0);
    fbx_p_time(p, "TimeSpanStop", stop);
    fbx_p_double(p, "CustomFrameRate", fps);
    return settings;
}

FbxRecord documents() {
    FbxRecord docs("Documents");
    docs.add(FbxRecord("Count")).i32(1);
    FbxRecord& doc = docs.add(FbxRecord("Document").i64(1).str("Scene").str("Scene"));
    FbxRecord& p = doc.add(FbxRecord("Properties70"));
    p.add(FbxRecord("P").str("SourceObject").str("object").str("").str(""));
    fbx_p_string(p, "ActiveAnimStackName", "");
    doc.add(FbxRecord("RootNode")).i64(0);
    return docs;
}

FbxRecord definitions(const std::map<std::string, int>& counts) {
    FbxRecord defs("Definitions");
    defs.add(FbxRecord("Version")).i32(100);
    int total = 1;
    for (const auto& [type, n] : counts) total += n;
    defs.add(FbxRecord("Count")).i32(total);
    defs.add(FbxRecord("ObjectType").str("GlobalSettings")).add(FbxRecord("Count")).i32(1);
    for (const auto& [type, n] : counts) defs.add(FbxRecord("ObjectType").str(type)).add(FbxRecord("Count")).i32(n);
    return defs;
}

// ---- the mesh ----------------------------------------------------------------------------------

FbxRecord layer_element(const std::string& type, const std::string& name, const std::string& mapping, const std::string& reference) {
    FbxRecord e(type);
    e.i32(0);  // layer 0
    e.add(FbxRecord("Version")).i32(101);
    e.add(FbxRecord("Name")).str(name);
    e.add(FbxRecord("MappingInformationType")).str(mapping);
    e.add(FbxRecord("ReferenceInformationType")).str(reference);
    return e;
}

int64_t add_geometry(FbxObjects& objects, const Mesh& mesh, const std::vector<int32_t>& materials, const std::string& name) {
    int64_t id = 0;
    FbxRecord& g = objects.add("Geometry", name, "Geometry", "Mesh", &id);
    g.add(FbxRecord("GeometryVersion")).i32(124);
    std::vector<double> points;
    for (const glm::vec3& p : mesh.positions) points.insert(points.end(), {double(p.x), double(p.y), double(p.z)});
    g.add(FbxRecord("Vertices")).f64s(points);
    // Polygon corners; the last of each polygon is stored as -(index + 1).
    std::vector<int32_t> corners(mesh.indices.begin(), mesh.indices.end());
    for (size_t i = 2; i < corners.size(); i += 3) corners[i] = -corners[i] - 1;
    g.add(FbxRecord("PolygonVertexIndex")).i32s(corners);

    FbxRecord layer("Layer");
    layer.i32(0);
    layer.add(FbxRecord("Version")).i32(100);
    const auto use = [&](const char* type) {
        FbxRecord& ref = layer.add(FbxRecord("LayerElement"));
        ref.add(FbxRecord("Type")).str(type);
        ref.add(FbxRecord("TypedIndex")).i32(0);
    };
    if (!mesh.normals.empty()) {
        std::vector<double> normals;
        for (const glm::vec3& n : mesh.normals) normals.insert(normals.end(), {double(n.x), double(n.y), double(n.z)});
        g.add(layer_element("LayerElementNormal", "", "ByVertice", "Direct")).add(FbxRecord("Normals")).f64s(normals);
        use("LayerElementNormal");
    }
    if (!mesh.uvs.empty()) {
        std::vector<double> uvs;
        for (const glm::vec2& uv : mesh.uvs) uvs.insert(uvs.end(), {double(uv.x), 1.0 - double(uv.y)});  // glTF's origin is top-left, FBX's bottom-left
        const std::vector<int32_t> uv_index(mesh.indices.begin(), mesh.indices.end());
        FbxRecord& e = g.add(layer_element("LayerElementUV", "UVMap", "ByPolygonVertex", "IndexToDirect"));
        e.add(FbxRecord("UV")).f64s(uvs);
        e.add(FbxRecord("UVIndex")).i32s(uv_index);
        use("LayerElementUV");
    }
    g.add(layer_element("LayerElementMaterial", "", "ByPolygon", "IndexToDirect")).add(FbxRecord("Materials")).i32s(materials);
    use("LayerElementMaterial");
    g.add(std::move(layer));
    return id;
}

// A Model's fixed fields, then its Properties70 for the caller to fill.
FbxRecord& model_common(FbxRecord& model) {
    model.add(FbxRecord("Version")).i32(232);
    model.add(FbxRecord("Shading")).boolean(true);
    model.add(FbxRecord("Culling")).str("CullingOff");
    return model.add(FbxRecord("Properties70"));
}

// ---- the skeleton and the skin -----------------------------------------------------------------

std::vector<int64_t> add_joints(FbxObjects& objects, const ExportContent& c) {
    const ExportSkeleton& s = c.skeleton;
    std::vector<int64_t> models(s.joints.size());
    for (size_t e = 0; e < s.joints.size(); ++e) {
        FbxRecord& model = objects.add("Model", s.names[e], "Model", "LimbNode", &models[e]);
        FbxRecord& p = model_common(model);
        const JointTransform& t = c.nodes.local[e];
        fbx_p_vector(p, "Lcl Translation", t.translation);
        fbx_p_vector(p, "Lcl Rotation", fbx_euler_xyz_degrees(t.rotation));
        fbx_p_vector(p, "Lcl Scaling", glm::dvec3(1.0));
        int64_t attribute = 0;
        FbxRecord& a = objects.add("NodeAttribute", s.names[e], "NodeAttribute", "LimbNode", &attribute);
        a.add(FbxRecord("TypeFlags")).str("Skeleton");
        objects.connect(attribute, models[e]);
        objects.connect(models[e], s.parents[e] >= 0 ? models[s.parents[e]] : 0);
    }
    return models;
}

// A Skin on the geometry; per weighted joint a Cluster with its vertices and weights, its bind
// as Transform (the mesh, at the origin, seen from the joint at bind: the inverse bind) and
// TransformLink (the joint's world at bind).
void add_skin(FbxObjects& objects, const ExportContent& c, int64_t geometry, const std::vector<int64_t>& joints, const std::string& name) {
    int64_t skin = 0;
    FbxRecord& s = objects.add("Deformer", name, "Deformer", "Skin", &skin);
    s.add(FbxRecord("Version")).i32(101);
    s.add(FbxRecord("Link_DeformAcuracy")).f64(50.0);
    objects.connect(skin, geometry);

    const SkinWeights& w = c.weights.weights;
    std::vector<std::vector<int32_t>> indexes(joints.size());
    std::vector<std::vector<double>> weights(joints.size());
    for (size_t v = 0; v < w.vertex_count(); ++v)
        for (int k = 0; k < w.slots; ++k) {
            const float weight = w.weights[v * w.slots + k];
            if (weight <= 0.0f) continue;
            indexes[w.bones[v * w.slots + k]].push_back(int32_t(v));
            weights[w.bones[v * w.slots + k]].push_back(double(weight));
        }
    for (size_t e = 0; e < joints.size(); ++e) {
        if (indexes[e].empty()) continue;  // an unweighted joint's bind is in the BindPose
        int64_t cluster = 0;
        FbxRecord& r = objects.add("Deformer", c.skeleton.names[e], "SubDeformer", "Cluster", &cluster);
        r.add(FbxRecord("Version")).i32(100);
        r.add(FbxRecord("UserData")).str("").str("");
        r.add(FbxRecord("Indexes")).i32s(indexes[e]);
        r.add(FbxRecord("Weights")).f64s(weights[e]);
        r.add(FbxRecord("Transform")).f64s(fbx_matrix(c.inverse_binds[e]));
        r.add(FbxRecord("TransformLink")).f64s(fbx_matrix(glm::inverse(c.inverse_binds[e])));
        objects.connect(cluster, skin);
        objects.connect(joints[e], cluster);
    }
}

void add_bind_pose(FbxObjects& objects, const ExportContent& c, int64_t mesh_model, const std::vector<int64_t>& joints) {
    FbxRecord& pose = objects.add("Pose", "BindPose", "Pose", "BindPose", nullptr);
    pose.add(FbxRecord("Type")).str("BindPose");
    pose.add(FbxRecord("Version")).i32(100);
    pose.add(FbxRecord("NbPoseNodes")).i32(int32_t(joints.size() + 1));
    const auto node = [&](int64_t id, const glm::dmat4& world) {
        FbxRecord& n = pose.add(FbxRecord("PoseNode"));
        n.add(FbxRecord("Node")).i64(id);
        n.add(FbxRecord("Matrix")).f64s(fbx_matrix(world));
    };
    node(mesh_model, glm::dmat4(1.0));
    for (size_t e = 0; e < joints.size(); ++e) node(joints[e], glm::inverse(c.inverse_binds[e]));
}

}  // namespace

std::vector<FbxRecord> fbx_scene(const Mesh& mesh, const ExportContent& c, const std::string& name) {
    FbxObjects objects;
    int64_t model = 0;
    model_common(objects.add("Model", name, "Model", "Mesh", &model));
    objects.connect(model, 0);
    size_t material_count = 0;
    const std::vector<int32_t> materials = fbx_triangle_materials(mesh, &material_count);
    const int64_t geometry = add_geometry(objects, mesh, materials, name);
    objects.connect(geometry, model);
    add_fbx_materials(objects, mesh, material_count, model);
    const std::vector<int64_t> joints = add_joints(objects, c);
    add_skin(objects, c, geometry, joints, name);
    add_bind_pose(objects, c, model, joints);
    const int64_t stop = add_fbx_takes(objects, c.clips, joints);

    std::vector<FbxRecord> top;
    add_head(top);
    top.push_back(global_settings(c.clips.empty() ? 30.0 : c.clips[0].fps, stop));
    top.push_back(documents());
    top.emplace_back("References");
    top.push_back(definitions(objects.counts()));
    top.push_back(objects.take_objects());
    top.push_back(objects.take_connections());
    FbxRecord takes("Takes");
    takes.add(FbxRecord("Current")).str("");
    top.push_back(std::move(takes));
    return top;
}

}  // namespace rs
