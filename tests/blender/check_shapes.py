# Blender as a real client of `palpebra shapes` (issue #19): run by
# tests/blender/run_blender_test.sh as
#   blender -b --factory-startup --python check_shapes.py -- SHAPES.glb REPORT.json OBJ_FOLDER
# It imports the .glb with Blender's own glTF importer and the OBJ folder with
# its OBJ importer (each shape file joined as a shape key by vertex order, as
# Blender's "Join as Shapes" does), and checks, for both:
#   - the shape-key names and count are the report's (ARKit's names);
#   - eyeLookDownLeft = 1 lowers the left upper lid (the visible edge's
#     midpoint, found from the report's probe vertices) by the amount palpebra
#     exported, within 0.05 mm;
#   - eyeBlinkRight = 1 closes the right eye: aperture <= 0.3 mm, while the
#     left stays open.
# Exit code 0 when every check holds, 1 otherwise (each failure printed).
import json
import sys

import numpy

# Debian's Blender 3.4 glTF importer uses numpy.bool, which numpy 1.24 removed.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

import bpy  # noqa: E402

argv = sys.argv[sys.argv.index("--") + 1:]
glb_path, report_path, obj_folder = argv[0], argv[1], argv[2]
report = json.load(open(report_path))
names = [s["name"] for s in report["shapes"]]
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def clear_scene():
    bpy.ops.object.select_all(action="SELECT")
    bpy.ops.object.delete()


def world_points(obj, mesh):
    """The mesh's vertices in world coordinates, as an n x 3 array."""
    co = numpy.empty(3 * len(mesh.vertices))
    mesh.vertices.foreach_get("co", co)
    co = co.reshape(-1, 3)
    mw = numpy.array(obj.matrix_world)
    return co @ mw[:3, :3].T + mw[:3, 3]


def nearest(obj, head_mm, scale):
    """Index of the vertex of obj's basis nearest a head-frame point (mm).
    Blender is Z-up: head (x, y, z) is Blender (x, -z, y); `scale` is Blender
    units per mm (0.001 for glTF's metres, 1 for the mm OBJ)."""
    target = numpy.array((head_mm[0], -head_mm[2], head_mm[1])) * scale
    d = numpy.linalg.norm(world_points(obj, obj.data) - target, axis=1)
    i = int(numpy.argmin(d))
    return i, float(d[i]) / scale


def evaluated_points(obj):
    dg = bpy.context.evaluated_depsgraph_get()
    ev = obj.evaluated_get(dg)
    mesh = ev.to_mesh()
    pts = world_points(obj, mesh)
    ev.to_mesh_clear()
    return pts


def probe_point(pts, probe_idx, t):
    a, b = probe_idx
    return pts[a] * (1 - t) + pts[b] * t


def run_checks(obj, scale, label):
    keys = obj.data.shape_keys
    check(keys is not None, label + ": has shape keys")
    if keys is None:
        return
    got = [k.name for k in keys.key_blocks][1:]  # [0] is the basis
    check(sorted(got) == sorted(names), label + ": shape keys %s are the report's %s" % (got, names))
    check(len(got) == len(names), label + ": %d shape keys, expected %d" % (len(got), len(names)))
    probes = {}
    for eye in ("left", "right"):
        for lid in ("upper", "lower"):
            p = report["probes"][eye][lid]
            ia, da = nearest(obj, p["a"], scale)
            ib, db = nearest(obj, p["b"], scale)
            check(da < 0.01 and db < 0.01, label + ": %s %s probe vertices found (%.4f, %.4f mm off)" % (eye, lid, da, db))
            probes[(eye, lid)] = ((ia, ib), p["t"])
    shape = {s["name"]: s for s in report["shapes"]}

    def set_only(name):
        for k in keys.key_blocks[1:]:
            k.value = 1.0 if k.name == name else 0.0

    def lid_z(pts, eye, lid):
        idx, t = probes[(eye, lid)]
        return float(probe_point(pts, idx, t)[2]) / scale  # Blender Z is head Y, mm

    set_only(None)
    rest = evaluated_points(obj)
    set_only("eyeLookDownLeft")
    down = evaluated_points(obj)
    moved = lid_z(down, "left", "upper") - lid_z(rest, "left", "upper")
    exported = shape["eyeLookDownLeft"]["eyes"]["left"]["upper_lid_mm"]
    check(exported < -1.0 and abs(moved - exported) <= 0.05,
          label + ": eyeLookDownLeft = 1 moves the left upper lid %.3f mm, exported %.3f mm (within 0.05)" % (moved, exported))
    set_only("eyeBlinkRight")
    blink = evaluated_points(obj)
    aperture_r = abs(lid_z(blink, "right", "upper") - lid_z(blink, "right", "lower"))
    aperture_l = abs(lid_z(blink, "left", "upper") - lid_z(blink, "left", "lower"))
    check(aperture_r <= 0.3, label + ": eyeBlinkRight = 1: right aperture %.3f mm <= 0.3" % aperture_r)
    check(aperture_l > 3.0, label + ": eyeBlinkRight = 1: left aperture %.3f mm stays open" % aperture_l)
    set_only(None)


# 1. The .glb, through Blender's glTF importer (metres).
clear_scene()
bpy.ops.import_scene.gltf(filepath=glb_path)
heads = [o for o in bpy.data.objects if o.type == "MESH" and o.data.shape_keys is not None]
check(len(heads) == 1, "glb: one mesh object with shape keys (%d)" % len(heads))
eyes = [o.name for o in bpy.data.objects if o.name.startswith("eye_")]
check(sorted(eyes) == ["eye_left", "eye_right"], "glb: the eyeballs are separate objects %s" % eyes)
if heads:
    run_checks(heads[0], 0.001, "glb")

# 2. The OBJ folder: neutral.obj, each shape's file joined as a shape key.
clear_scene()
import os  # noqa: E402


def import_obj(path):
    before = set(bpy.data.objects)
    bpy.ops.wm.obj_import(filepath=path)
    new = [o for o in bpy.data.objects if o not in before and o.type == "MESH"]
    return new[0] if len(new) == 1 else None


neutral = import_obj(os.path.join(obj_folder, "neutral.obj"))
check(neutral is not None, "obj: neutral.obj imports as one object")
if neutral is not None:
    neutral.shape_key_add(name="Basis")
    for name in names:
        other = import_obj(os.path.join(obj_folder, name + ".obj"))
        ok = other is not None and len(other.data.vertices) == len(neutral.data.vertices)
        check(ok, "obj: %s.obj has neutral's %d vertices" % (name, len(neutral.data.vertices)))
        if not ok:
            continue
        key = neutral.shape_key_add(name=name)
        co = numpy.empty(3 * len(other.data.vertices))
        other.data.vertices.foreach_get("co", co)
        key.data.foreach_set("co", co)
        bpy.data.objects.remove(other)
    run_checks(neutral, 1.0, "obj")

print("blender check: %d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
