#include "core/pose/pose_file.h"

#include "core/base/atomic_write.h"
#include "core/base/json_util.h"
#include "core/pose/named_pose.h"

namespace rs {

RigPose load_pose(const Rig& rig, const std::string& path) {
    return resolve_pose(rig, named_pose_from_json(parse_json(read_text_file(path), path), path), path);
}

void save_pose(const Rig& rig, const RigPose& pose, const std::string& path) {
    write_file_atomic(path, named_pose_json(capture_pose(rig, pose)).dump(2) + "\n");
}

}  // namespace rs
