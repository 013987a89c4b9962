# Imports FBX files into Blender, as a user would (File > Import > FBX, default options), and
# writes what Blender made of each as JSON, for the FBX export tests (tests/e2e/test_cli_fbx.cpp);
# a .glb or .gltf goes through File > Import > glTF 2.0 instead (its animations as actions named
# "ANIMATION_ARMATURE", reported as takes named ANIMATION, their first frame Blender's frame 0):
#   blender -b --factory-startup --python tools/blender/fbx_check.py -- IN.fbx OUT.json [IN2.fbx OUT2.json ...]
# Per file: "armatures" (how many), "bones" (the first armature's bone names), "meshes", and for
# the skinned mesh "groups" (per vertex, how many vertex groups weigh it above 0), "positions"
# (per vertex, its world position after the modifiers, the armature's among them, in the current
# frame, flattened x y z in Blender's frame: Z up), "materials" (name, base colour RGBA, and whether an
# embedded image feeds the base colour),
# "images" (how many carry pixels), "clips": per action on the armature (an FBX take,
# "ARMATURE|TAKE"), the positions with that action applied at its first frame, "takes": per
# take, its first and last keyed frame, the scene's frame rate and the positions at every whole
# frame from first to last (scene.frame_set, as the timeline plays it).
# Several files in one run, because starting Blender takes most of the time.
import json
import sys

import bpy
import numpy

# Debian 12's Blender 3.4 glTF importer still uses numpy.bool, which numpy 1.24 removed.
if not hasattr(numpy, "bool"):
    numpy.bool = bool


def evaluated_positions(obj):
    depsgraph = bpy.context.evaluated_depsgraph_get()
    evaluated = obj.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    world = evaluated.matrix_world
    out = []
    for v in mesh.vertices:
        p = world @ v.co
        out += [p.x, p.y, p.z]
    evaluated.to_mesh_clear()
    return out


# The first and last frame any of the action's curves has a key on (action.frame_range pads a
# single key to two frames).
def keyed_range(action):
    frames = [k.co[0] for c in action.fcurves for k in c.keyframe_points]
    return (round(min(frames)), round(max(frames))) if frames else (1, 1)


def check(path):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    gltf = path.lower().endswith((".glb", ".gltf"))
    if gltf:
        bpy.ops.import_scene.gltf(filepath=path)
    else:
        bpy.ops.import_scene.fbx(filepath=path)
    scene = bpy.context.scene
    armatures = [o for o in scene.objects if o.type == 'ARMATURE']
    meshes = [o for o in scene.objects if o.type == 'MESH']
    skinned = [o for o in meshes if any(m.type == 'ARMATURE' for m in o.modifiers)]
    result = {
        "armatures": len(armatures),
        "bones": [b.name for b in armatures[0].data.bones] if armatures else [],
        "meshes": len(meshes),
        "skinned_meshes": len(skinned),
    }
    if not skinned:
        return result
    body = skinned[0]
    result["groups"] = [sum(1 for g in v.groups if g.weight > 0.0) for v in body.data.vertices]
    result["positions"] = evaluated_positions(body)
    result["materials"] = []
    for slot in body.material_slots:
        color = [1.0, 1.0, 1.0, 1.0]
        textured = False
        material = slot.material
        if material and material.use_nodes:
            bsdf = next((n for n in material.node_tree.nodes if n.type == 'BSDF_PRINCIPLED'), None)
            if bsdf:
                color = list(bsdf.inputs['Base Color'].default_value)
                color[3] = bsdf.inputs['Alpha'].default_value
                links = bsdf.inputs['Base Color'].links
                image = links[0].from_node.image if links and links[0].from_node.type == 'TEX_IMAGE' else None
                textured = bool(image and image.packed_file)
        result["materials"].append({"name": material.name if material else "", "color": color, "textured": textured})
    result["images"] = sum(1 for i in bpy.data.images if i.has_data or i.packed_file)
    result["clips"] = {}
    result["takes"] = {}
    arm = armatures[0]
    if arm.animation_data:
        for action in bpy.data.actions:
            if gltf and not action.name.endswith("_" + arm.name):
                continue
            if not gltf and not action.name.startswith(arm.name + "|"):
                continue
            arm.animation_data.action = action
            first, last = keyed_range(action)
            frames = []
            for f in range(first, last + 1):
                scene.frame_set(f)
                frames.append(evaluated_positions(body))
            take = action.name[: -len(arm.name) - 1] if gltf else action.name.split("|")[1]
            result["clips"][take] = frames[0]
            result["takes"][take] = {"first": first, "last": last, "fps": scene.render.fps / scene.render.fps_base, "frames": frames}
    return result


def main():
    args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if not args or len(args) % 2:
        print("usage: blender -b --factory-startup --python fbx_check.py -- IN.fbx OUT.json [IN.fbx OUT.json ...]", file=sys.stderr)
        sys.exit(2)
    for path, out in zip(args[0::2], args[1::2]):
        with open(out, "w") as f:
            json.dump(check(path), f)


main()
