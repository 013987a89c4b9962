// The renderer's GPU copies of a document: its mesh, skin weights, CPU-skinned vertices and
// heat map. Each is uploaded when the document's revision of it differs from the one this
// cache last uploaded, so nothing outside has to tell the renderer what changed.
#pragma once
#include "core/document/document.h"
#include "render/scene_renderer.h"

namespace rs {

class DocumentBuffers {
public:
    void sync(const Document& doc, SceneRenderer& renderer);  // once a frame, before drawing

private:
    Revisions uploaded_;  // all 0: a new document's mesh (revision 1 once opened) uploads first
};

}  // namespace rs
