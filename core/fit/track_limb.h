// Following a limb through a stack of parallel cross-sections, from its free end towards the
// body: the piece nearest the last centre is the limb's next section, until the piece suddenly
// grows (the limb has joined the torso) or a caller's test says the limb has ended.
#pragma once
#include "core/fit/mesh_slicer.h"

#include <functional>
#include <vector>

namespace rs {

struct LimbSample {
    float value = 0.0f;  // the slicing plane: p[axis] == value
    SliceCluster piece;  // the limb's section there
};

struct LimbTrack {
    std::vector<LimbSample> samples;  // from the start towards the body
    float end_value = 0.0f;           // the plane where the limb joined the body (or ran out)
    bool joined = false;              // it ended by joining something bigger
};

struct TrackOptions {
    int axis = 1;            // slicing axis
    float start = 0.0f;      // first plane
    float step = 0.0f;       // signed step between planes
    int max_steps = 0;
    float link = 0.0f;       // MeshSlicer::slice's link distance
    float grow_limit = 1.8f; // a section wider than this times the median width so far has joined
};

// `seed` picks the first section (the piece nearest to it). `stop` (may be empty) ends the
// track before a section it rejects, e.g. a left leg section reaching across the mirror plane.
LimbTrack track_limb(const MeshSlicer& slicer, const TrackOptions& options, const glm::vec3& seed,
                     const std::function<bool(const SliceCluster&)>& stop = {});

// The width of a section in its plane: the larger side of its box.
float section_width(const SliceCluster& c, int axis);

// Distance from a point to a section's box, in the section's plane (0 inside).
float distance_to_section(const SliceCluster& c, const glm::vec3& p, int axis);

// The track's centre at plane `value`, interpolated between samples (clamped at the ends).
glm::vec3 track_centre(const LimbTrack& track, float value);

}  // namespace rs
