// The renderer's GPU copies of a document: its mesh, skin weights, CPU-skinned vertices and
// heat map. Each is uploaded when the document's revision of it differs from the one this
// cache last uploaded, so nothing outside has to tell the renderer what changed.
#pragma once
#include "core/document/document.h"
#include "render/scene_renderer.h"

namespace rs {

class DocumentBuffers {
public:
    // Once a frame, before drawing. Returns the problems of a newly uploaded mesh's textures
    // (one line each, for the status bar and the log), so each is named once.
    std::vector<std::string> sync(const Document& doc, SceneRenderer& renderer);

private:
    Revisions uploaded_;  // all 0: a new document's mesh (revision 1 once opened) uploads first
};

}  // namespace rs
