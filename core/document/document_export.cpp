#include "core/document/document_export.h"
#include "core/document/start_folder.h"

#include "core/project/scene_rig.h"
#include "core/project/scene_weights.h"
#include "core/skin/rig_binding.h"

#include <filesystem>

namespace fs = std::filesystem;

namespace rs {

namespace {

// Whether the widgets still give the rig that was built (a rebuild takes about a millisecond).
bool rig_matches_widgets(const Document& doc) {
    try {
        const Skeleton now = build_scene_rig(doc.scene()).result.rig.skeleton;
        const Skeleton& built = doc.rig()->skeleton;
        if (now.joints.size() != built.joints.size()) return false;
        for (size_t j = 0; j < now.joints.size(); ++j)
            if (now.joints[j].name != built.joints[j].name || now.joints[j].rest != built.joints[j].rest) return false;
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

// The background weights when they are ready for this rig with enough influences.
const SkinWeights* ready_weights(const Document& doc, int influences) {
    const std::optional<SkinWeights>& w = doc.weights();
    if (!w || w->slots < influences || w->vertex_count() != doc.scene().mesh.vertex_count()) return nullptr;
    return &*w;
}

std::string why_not(const Document& doc, const ExportChoices& choices) {
    if (!doc.rig()) return "Build the rig first (Build Rig or B).";
    if (!is_export_path(choices.path)) return "The file must end with .glb, .gltf or .fbx.";
    if (!rig_matches_widgets(doc)) return "The widgets moved since the last build: build the rig again (B) to export them.";
    return "";
}

}  // namespace

std::string default_export_path(const Document& doc) {
    const Scene& scene = doc.scene();
    const std::string base = scene.project_path.empty() ? scene.project.mesh_path : scene.project_path;
    if (base.empty()) return "character_rigged.glb";
    fs::path p(base);
    std::string stem = p.stem().string();
    if (stem.size() > 4 && stem.ends_with(".rig")) stem.resize(stem.size() - 4);  // NAME.rig.json
    if (!stem.ends_with("_rigged")) stem += "_rigged";                             // not over the mesh itself
    return (fs::path(start_folder(scene)) / (stem + ".glb")).string();  // home when that folder is not writable
}

std::optional<ExportReport> plan_document_export(const Document& doc, const ExportChoices& choices, std::string* why) {
    std::string reason = why_not(doc, choices);
    const SkinWeights* weights = reason.empty() ? ready_weights(doc, choices.options.influences) : nullptr;
    if (reason.empty() && !weights)
        reason = doc.weights_job() ? "The skin weights are still computing; Export computes them now instead (a moment)."
                                   : "Export binds the skin with " + std::to_string(choices.options.influences) + " influences first (a moment).";
    if (reason.empty()) {
        try {
            return plan_export(doc.scene(), *doc.rig(), doc.pose(), *weights, choices.options, choices.path);
        } catch (const std::exception& e) {
            reason = e.what();
        }
    }
    if (why) *why = reason;
    return std::nullopt;
}

std::optional<ExportReport> export_document(Document& doc, const ExportChoices& choices) {
    const auto fail = [&](const std::string& message) -> std::optional<ExportReport> {
        doc.report("export failed: " + message, true);
        return std::nullopt;
    };
    if (const std::string reason = why_not(doc, choices); !reason.empty()) return fail(reason);
    try {
        std::optional<SkinWeights> bound;
        const SkinWeights* weights = ready_weights(doc, choices.options.influences);
        if (!weights) {  // not ready, or fewer influences than chosen: bind now, on this thread (painting kept)
            std::vector<std::string> notes;
            bound = scene_weights(doc.scene(), *doc.rig(), choices.options.influences, &notes);
            for (const std::string& n : notes) doc.log("export: " + n);
            weights = &*bound;
        }
        const ExportReport report = export_scene(doc.scene(), *doc.rig(), doc.pose(), *weights, choices.options, choices.path);
        for (const std::string& line : export_report_lines(report)) doc.log("export: " + line);
        doc.report("exported " + choices.path + " (" + std::to_string(report.bytes / 1024) + " KiB, " +
                   std::to_string(report.joints) + " joints" +
                   (report.flags.empty() ? "" : ", " + std::to_string(report.flags.size()) + " flags") + ")");
        return report;
    } catch (const std::exception& e) {
        return fail(e.what());
    }
}

}  // namespace rs
