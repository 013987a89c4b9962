# Blender's own automatic weights (Object > Parent > With Automatic Weights, bone heat) on a mesh
# and a skeleton given as JSON, for the posed-deformation test's reference where a character has
# no artist weights (tests/core/test_posed_deformation.cpp):
#   blender -b --factory-startup --python tools/blender/bone_heat.py -- IN.json OUT.json [IN2 OUT2 ...]
# IN: {"positions": [x,y,z,...], "triangles": [a,b,c,...], "bones": [{"name", "head": [x,y,z],
# "tail": [x,y,z], "parent": index or -1, "deform": bool}]}. The mesh is welded first (vertices
# within 1e-6 of the diagonal become one, as the shared assets' Blender figures were made), since
# bone heat needs the surface connected. OUT: {"weights": per input vertex [[bone, weight], ...]}.
# Bones of no length get a short tail (Blender drops them otherwise) and deform nothing.
import json
import sys

import bpy
from mathutils import Vector


def welded(positions, triangles):
    points = [Vector(positions[i:i + 3]) for i in range(0, len(positions), 3)]
    low = Vector(tuple(min(p[k] for p in points) for k in range(3)))
    high = Vector(tuple(max(p[k] for p in points) for k in range(3)))
    cell = max((high - low).length * 1e-6, 1e-12)
    first, index_of, verts = {}, [], []
    for p in points:
        key = tuple(round(c / cell) for c in p)
        if key not in first:
            first[key] = len(verts)
            verts.append(p)
        index_of.append(first[key])
    faces, seen = [], set()
    for i in range(0, len(triangles), 3):
        f = tuple(index_of[v] for v in triangles[i:i + 3])
        if len(set(f)) == 3 and frozenset(f) not in seen:
            seen.add(frozenset(f))
            faces.append(f)
    return verts, faces, index_of, (high - low).length


def armature(bones, diagonal):
    data = bpy.data.armatures.new("skeleton")
    rig = bpy.data.objects.new("skeleton", data)
    bpy.context.scene.collection.objects.link(rig)
    bpy.context.view_layer.objects.active = rig
    bpy.ops.object.mode_set(mode='EDIT')
    edit = []
    for b in bones:
        e = data.edit_bones.new(b["name"])
        e.head = Vector(b["head"])
        tail = Vector(b["tail"])
        short = (tail - e.head).length < 1e-5 * diagonal
        e.tail = e.head + Vector((0.0, 0.0, 1e-3 * diagonal)) if short else tail
        e.use_deform = bool(b["deform"]) and not short
        edit.append(e)
    for b, e in zip(bones, edit):
        if b["parent"] >= 0:
            e.parent = edit[b["parent"]]
    bpy.ops.object.mode_set(mode='OBJECT')
    return rig


def bone_heat(src, dst):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    with open(src) as f:
        d = json.load(f)
    verts, faces, index_of, diagonal = welded(d["positions"], d["triangles"])
    mesh = bpy.data.meshes.new("mesh")
    mesh.from_pydata(verts, [], faces)
    mesh.update()
    body = bpy.data.objects.new("mesh", mesh)
    bpy.context.scene.collection.objects.link(body)
    rig = armature(d["bones"], diagonal)
    bpy.ops.object.select_all(action='DESELECT')
    body.select_set(True)
    rig.select_set(True)
    bpy.context.view_layer.objects.active = rig
    bpy.ops.object.parent_set(type='ARMATURE_AUTO')
    bone_index = {b["name"]: i for i, b in enumerate(d["bones"])}
    group_bone = {g.index: bone_index[g.name] for g in body.vertex_groups if g.name in bone_index}
    per_welded = [[[group_bone[g.group], g.weight] for g in v.groups if g.group in group_bone and g.weight > 0.0]
                  for v in mesh.vertices]
    with open(dst, "w") as f:
        json.dump({"weights": [per_welded[w] for w in index_of]}, f)


args = sys.argv[sys.argv.index("--") + 1:]
for i in range(0, len(args) - 1, 2):
    bone_heat(args[i], args[i + 1])
