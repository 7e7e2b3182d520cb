# Blender's Export Paper Model add-on, headless, on one mesh at one printed size, for comparing
# sheets with foldkit's (issue 16). Run by bench/blender/paper_model.sh:
#   blender -b --factory-startup -P paper_model.py -- MESH SIZE_MM OUT.svg [PAPER_W_MM PAPER_H_MM]
# The mesh (OBJ or OFF, read here so that both tools see the same triangles) is scaled so that its
# largest extent is SIZE_MM, islands are limited to the printable area (page less margin and tabs,
# as the add-on's own auto scale measures it), and the net is exported as SVG with tabs and numbers.
# Prints one JSON line: islands, pages, tabs, and the tabs lower than 1 mm (slivers a child cannot
# glue: the add-on narrows a tab to the angle of a slit instead of leaving it out).
import json
import sys

import addon_utils
import bmesh
import bpy
import mathutils as M


def read_mesh(path):
    verts, faces = [], []
    with open(path) as f:
        if path.lower().endswith(".off"):
            words = f.read().split()
            start = 1 if words[0].upper() == "OFF" else 0
            nv, nf = int(words[start]), int(words[start + 1])
            at = start + 3
            for _ in range(nv):
                verts.append(tuple(float(w) for w in words[at:at + 3]))
                at += 3
            for _ in range(nf):
                k = int(words[at])
                faces.append(tuple(int(w) for w in words[at + 1:at + 1 + k]))
                at += 1 + k
        else:
            for line in f:
                p = line.split()
                if not p:
                    continue
                if p[0] == "v":
                    verts.append(tuple(float(w) for w in p[1:4]))
                elif p[0] == "f":
                    faces.append(tuple(int(w.split("/")[0]) - 1 for w in p[1:]))
    return verts, faces


def main():
    argv = sys.argv[sys.argv.index("--") + 1:]
    path, size_mm, out = argv[0], float(argv[1]), argv[2]
    paper_w = float(argv[3]) / 1000 if len(argv) > 3 else 0.210
    paper_h = float(argv[4]) / 1000 if len(argv) > 4 else 0.297
    bpy.ops.wm.read_factory_settings(use_empty=True)
    addon_utils.enable("io_export_paper_model", default_set=True)
    import io_export_paper_model as pm

    verts, faces = read_mesh(path)
    lo = [min(v[i] for v in verts) for i in range(3)]
    hi = [max(v[i] for v in verts) for i in range(3)]
    s = size_mm / 1000 / max(hi[i] - lo[i] for i in range(3))  # Blender metres
    mesh = bpy.data.meshes.new("model")
    mesh.from_pydata([tuple(s * c for c in v) for v in verts], [], faces)
    mesh.update()
    obj = bpy.data.objects.new("model", mesh)
    bpy.context.collection.objects.link(obj)
    bpy.context.view_layer.objects.active = obj
    obj.select_set(True)
    bpy.ops.object.mode_set(mode="EDIT")

    margin, tab = 0.005, 0.005  # the add-on's defaults
    cage = M.Vector((paper_w - 2 * (margin + tab), paper_h - 2 * (margin + tab)))
    sce = bpy.context.scene
    sce.paper_model.limit_by_page = True
    sce.paper_model.output_size_x, sce.paper_model.output_size_y = cage.x, cage.y
    sce.paper_model.use_auto_scale = False
    sce.paper_model.scale = 1
    result = bpy.ops.export_mesh.paper_model(
        filepath=out, file_format="SVG", output_size_x=paper_w, output_size_y=paper_h, output_margin=margin,
        sticker_width=tab, scale=1, do_create_stickers=True, do_create_numbers=True)
    # The islands and tabs the export drew, made again the add-on's way on a fresh unfolder (the
    # operator keeps its own).
    check = pm.Unfolder(obj)
    check.prepare(cage, scale=1, limit_by_page=True)
    check.mesh.scale_islands(1)
    check.mesh.generate_stickers(tab, True)
    heights = []
    for island in check.mesh.islands:
        for mark in island.markers:
            if isinstance(mark, pm.Sticker):
                a, b = mark.points[0], mark.points[-1]
                edge = (b - a)
                top = max(abs(edge.x * (p - a).y - edge.y * (p - a).x) / edge.length for p in mark.points)
                heights.append(top * 1000)
    check.mesh.finalize_islands(M.Vector((paper_w - 2 * margin, paper_h - 2 * margin)), title_height=tab * 1.2)
    check.mesh.fit_islands(M.Vector((paper_w - 2 * margin, paper_h - 2 * margin)))
    print("PAPER_MODEL " + json.dumps({
        "result": sorted(result), "islands": len(check.mesh.islands),
        "pages": len(check.mesh.pages), "tabs": len(heights),
        "tabs_under_1mm": sum(1 for h in heights if h < 1.0), "tabs_under_2mm": sum(1 for h in heights if h < 2.0),
        "lowest_tab_mm": round(min(heights), 2) if heights else None}))


main()
