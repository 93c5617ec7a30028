# The anchor frame of docs/PERFORMANCE.md in Blender 3.4 Cycles, built from our own export of
# that frame (`iamatree export --format obj` code, app/exporters.cpp, as written by
# bench/render_anchor DIR): DIR/anchor.obj + .mtl (leaf quads with uvs, map_d leaf mask) and the
# DIR/anchor.camera.json sidecar (camera, sun, sky, render settings, OpenPBR material values).
#
#   blender -b --factory-startup --python bench/cycles_anchor.py -- \
#       --dir DIR [--stem anchor] [--out OUT.exr] [--spp 16] [--seed 0] [--threads 2] [--no-render]
#       [--opaque-leaves]
#
# Prints one line "cycles: spp N seed S render_s X cpu_s Y path_tracing_s Z sync_s W" where render_s
# and cpu_s (wall and process CPU seconds, all threads) cover only the bpy.ops.render.render()
# call (scene sync, BVH build, path tracing, film), not Blender start-up or the OBJ import;
# path_tracing_s and sync_s are Cycles' own split of it when it reports one (render-result
# metadata "cycles.<layer>.render_time" / "synchronization_time"), else -1. --no-render stops
# after building the scene (a baseline for timing the whole process from outside).
#
# Mapping of our scene onto Cycles (docs/PERFORMANCE.md, "Cycles (Blender 3.4) on the same frame"):
#  - world: right-handed Z-up metres, imported with forward = Y, up = Z (identity; checked below
#    from the bounding box). Camera: position/look-at/up, vertical fov, sensor fit VERTICAL.
#  - sun: Blender sun lamp, strength = irradiance [W/m^2] (Cycles' sun strength is irradiance on
#    a plane facing it), colour = irradiance / strength, angle = angular diameter.
#  - sky "gradient": L = horizon + (zenith - horizon) * dz for dz >= 0, `ground` below the horizon,
#    times intensity (a world node tree on the view direction); "constant": one colour.
#  - leaves (leaf_* groups of the .mtl, colour = Kd): (1 - t) Diffuse(Kd) + t Translucent(Kd * tc),
#    t = transmission_weight, tc = transmission_color (our thin leaf BSDF, bsdf.h), shown where
#    the map_d mask's alpha >= 0.5 (closest texel, as our Embree filter), Transparent elsewhere
#    (and a geometry_opacity < 1 as a Transparent mix); Kd times base_weight.
#  - bark, leaves: with specular_weight w > 0, our GGX layer as Mix(w * Schlick F(view), base,
#    Glossy GGX, roughness = specular_roughness) (specular_layer below); ground: Diffuse(Kd).
#  - max depth D path vertices after the camera = Cycles max_bounces D - 1 (0 bounces = direct
#    light only); transparent bounces (alpha leaves) 64, uncounted by our renderer; no clamping,
#    no glossy filter, no adaptive sampling, no denoising; Blackman-Harris filter of width
#    2 * filter_radius_px (Cycles' width is the full support).
import argparse
import json
import math
import os
import sys
import time

import bpy
from mathutils import Matrix, Vector


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="cycles_anchor.py")
    p.add_argument("--dir", required=True, help="export directory (anchor.obj, .mtl, .camera.json)")
    p.add_argument("--stem", default="anchor")
    p.add_argument("--out", default="", help="EXR to write (default DIR/STEM_cycles.exr)")
    p.add_argument("--spp", type=int, default=0, help="samples per pixel (default: the export's)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--no-render", action="store_true")
    p.add_argument("--opaque-leaves", action="store_true",
                   help="ignore map_d (square opaque leaves, as Embree's tutorial renders them)")
    return p.parse_args(argv)


def read_mtl(path):
    """newmtl name -> {"Kd": (r, g, b), "map_d": file or None}."""
    mats, cur = {}, None
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w or w[0].startswith("#"):
                continue
            if w[0] == "newmtl":
                cur = mats.setdefault(w[1], {"Kd": (0.5, 0.5, 0.5), "map_d": None})
            elif cur is not None and w[0] == "Kd":
                cur["Kd"] = tuple(float(x) for x in w[1:4])
            elif cur is not None and w[0] == "map_d":
                cur["map_d"] = w[-1]
    return mats


def rgba(c):
    return (c[0], c[1], c[2], 1.0)


def math_node(nt, op, a, b=None):
    n = nt.nodes.new("ShaderNodeMath")
    n.operation = op
    for i, v in enumerate((a, b)):
        if v is None:
            continue
        if isinstance(v, (int, float)):
            n.inputs[i].default_value = float(v)
        else:
            nt.links.new(v, n.inputs[i])
    return n.outputs["Value"]


def specular_layer(nt, base, m):
    """Our GGX dielectric layer over `base` (a shader socket): (1 - w F) base + w F GGX(alpha),
    F = Schlick's Fresnel of the view angle, F0 = ((ior-1)/(ior+1))^2, w = specular_weight,
    Blender roughness = specular_roughness (alpha = roughness^2 in both). Cycles' Fresnel node is
    avoided: it inverts the ior on back faces, wrong for a thin-walled leaf. Single-scatter GGX."""
    w = float(m.get("specular_weight", 0.0)) if m else 0.0
    if w <= 0.0:
        return base
    ior = float(m.get("specular_ior", 1.5))
    f0 = ((ior - 1.0) / (ior + 1.0)) ** 2
    geo = nt.nodes.new("ShaderNodeNewGeometry")  # Normal faces the incoming ray on both sides
    dot = nt.nodes.new("ShaderNodeVectorMath")
    dot.operation = "DOT_PRODUCT"
    nt.links.new(geo.outputs["Incoming"], dot.inputs[0])
    nt.links.new(geo.outputs["Normal"], dot.inputs[1])
    cos_o = math_node(nt, "MAXIMUM", dot.outputs["Value"], 0.0)
    one_minus = math_node(nt, "SUBTRACT", 1.0, cos_o)
    schlick = math_node(nt, "MULTIPLY_ADD", math_node(nt, "POWER", one_minus, 5.0), 1.0 - f0)
    schlick.node.inputs[2].default_value = f0
    fac = math_node(nt, "MULTIPLY", schlick, w)
    glossy = nt.nodes.new("ShaderNodeBsdfGlossy")
    glossy.distribution = "GGX"
    glossy.inputs["Roughness"].default_value = float(m.get("specular_roughness", 0.5))
    c = m.get("specular_color", [1.0, 1.0, 1.0])
    glossy.inputs["Color"].default_value = rgba(c)
    mix = nt.nodes.new("ShaderNodeMixShader")
    nt.links.new(fac, mix.inputs["Fac"])
    nt.links.new(base, mix.inputs[1])
    nt.links.new(glossy.outputs["BSDF"], mix.inputs[2])
    return mix.outputs["Shader"]


def build_leaf(nt, kd, leaf, mask_image):
    t = float(leaf.get("transmission_weight", 0.0))
    tc = leaf.get("transmission_color", [1.0, 1.0, 1.0])
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    diffuse = nt.nodes.new("ShaderNodeBsdfDiffuse")
    kd = [c * float(leaf.get("base_weight", 1.0)) for c in kd]  # the .mtl holds the bare albedo
    diffuse.inputs["Color"].default_value = rgba(kd)
    translucent = nt.nodes.new("ShaderNodeBsdfTranslucent")
    translucent.inputs["Color"].default_value = rgba([kd[i] * tc[i] for i in range(3)])
    sheet = nt.nodes.new("ShaderNodeMixShader")
    sheet.inputs["Fac"].default_value = t
    nt.links.new(diffuse.outputs["BSDF"], sheet.inputs[1])
    nt.links.new(translucent.outputs["BSDF"], sheet.inputs[2])
    surface = specular_layer(nt, sheet.outputs["Shader"], leaf)
    opacity = float(leaf.get("geometry_opacity", 1.0))
    if mask_image is not None or opacity < 1.0:
        cut = opacity
        if mask_image is not None:
            uv = nt.nodes.new("ShaderNodeTexCoord")
            tex = nt.nodes.new("ShaderNodeTexImage")
            tex.image = mask_image
            tex.interpolation = "Closest"
            nt.links.new(uv.outputs["UV"], tex.inputs["Vector"])
            cut = math_node(nt, "MULTIPLY", math_node(nt, "GREATER_THAN", tex.outputs["Alpha"], 0.4999), opacity)
        transparent = nt.nodes.new("ShaderNodeBsdfTransparent")
        alpha = nt.nodes.new("ShaderNodeMixShader")
        if isinstance(cut, float):
            alpha.inputs["Fac"].default_value = cut
        else:
            nt.links.new(cut, alpha.inputs["Fac"])
        nt.links.new(transparent.outputs["BSDF"], alpha.inputs[1])
        nt.links.new(surface, alpha.inputs[2])
        surface = alpha.outputs["Shader"]
    nt.links.new(surface, out.inputs["Surface"])


def build_opaque(nt, kd, m):
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    diffuse = nt.nodes.new("ShaderNodeBsdfDiffuse")
    diffuse.inputs["Color"].default_value = rgba(kd)
    nt.links.new(specular_layer(nt, diffuse.outputs["BSDF"], m), out.inputs["Surface"])


def build_world(scene, sky):
    world = bpy.data.worlds.new("iamatree_sky")
    scene.world = world
    world.use_nodes = True
    nt = world.node_tree
    nt.nodes.clear()
    out = nt.nodes.new("ShaderNodeOutputWorld")
    bg = nt.nodes.new("ShaderNodeBackground")
    bg.inputs["Strength"].default_value = float(sky.get("intensity", 1.0))
    kind = sky.get("type", "gradient")
    if kind == "gradient":
        coord = nt.nodes.new("ShaderNodeTexCoord")  # world "Generated" = the view direction
        xyz = nt.nodes.new("ShaderNodeSeparateXYZ")
        nt.links.new(coord.outputs["Generated"], xyz.inputs["Vector"])
        blend = nt.nodes.new("ShaderNodeMixRGB")  # horizon + (zenith - horizon) * clamp(dz)
        blend.use_clamp = False
        blend.inputs["Color1"].default_value = rgba(sky["horizon"])
        blend.inputs["Color2"].default_value = rgba(sky["zenith"])
        clampz = nt.nodes.new("ShaderNodeClamp")
        nt.links.new(xyz.outputs["Z"], clampz.inputs["Value"])
        nt.links.new(clampz.outputs["Result"], blend.inputs["Fac"])
        below = nt.nodes.new("ShaderNodeMath")
        below.operation = "LESS_THAN"
        below.inputs[1].default_value = 0.0
        nt.links.new(xyz.outputs["Z"], below.inputs[0])
        ground = nt.nodes.new("ShaderNodeMixRGB")
        ground.inputs["Color2"].default_value = rgba(sky["ground"])
        nt.links.new(below.outputs["Value"], ground.inputs["Fac"])
        nt.links.new(blend.outputs["Color"], ground.inputs["Color1"])
        nt.links.new(ground.outputs["Color"], bg.inputs["Color"])
    elif kind == "constant":
        bg.inputs["Color"].default_value = rgba(sky["constant"])
    else:
        sys.exit("cycles_anchor.py: sky type '%s' is not mapped (gradient and constant are)" % kind)
    nt.links.new(bg.outputs["Background"], out.inputs["Surface"])
    world.cycles.sampling_method = "AUTOMATIC"  # importance map of the world, MIS with BSDF rays


def exr_string_attributes(path):
    """The string attributes of an OpenEXR header (name -> value); {} if unreadable."""
    out = {}
    try:
        with open(path, "rb") as f:
            data = f.read(1 << 16)
    except OSError:
        return out
    if data[:4] != b"\x76\x2f\x31\x01":
        return out
    i = 8
    while i < len(data) and data[i] != 0:
        name_end = data.index(b"\0", i)
        type_end = data.index(b"\0", name_end + 1)
        size = int.from_bytes(data[type_end + 1:type_end + 5], "little")
        value = data[type_end + 5:type_end + 5 + size]
        if data[name_end + 1:type_end] == b"string":
            out[data[i:name_end].decode("utf-8", "replace")] = value.decode("utf-8", "replace")
        i = type_end + 5 + size
    return out


def clock_seconds(text):
    """'00:09.00' or '01:02:03.50' -> seconds."""
    s = 0.0
    for part in text.strip().split(":"):
        s = 60.0 * s + float(part)
    return s


def look_at_matrix(position, look_at, up):
    pos, fwd = Vector(position), (Vector(look_at) - Vector(position)).normalized()
    right = fwd.cross(Vector(up)).normalized()
    true_up = right.cross(fwd)
    # Blender cameras look down their local -Z with +Y up.
    rot = Matrix((right, true_up, -fwd)).transposed()
    m = rot.to_4x4()
    m.translation = pos
    return m


def main():
    a = parse_args()
    stem = os.path.join(a.dir, a.stem)
    with open(stem + ".camera.json") as f:
        info = json.load(f)
    mtl = read_mtl(stem + ".mtl")
    materials = info.get("materials", {})
    leaf = materials.get(info.get("leaf_material", "leaf"), {})

    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    t0 = time.perf_counter()
    bpy.ops.wm.obj_import(filepath=stem + ".obj", forward_axis="Y", up_axis="Z")
    import_s = time.perf_counter() - t0
    lo = Vector((1e30,) * 3)
    hi = Vector((-1e30,) * 3)
    for ob in scene.objects:
        for c in ob.bound_box:
            w = ob.matrix_world @ Vector(c)
            lo = Vector(map(min, lo, w))
            hi = Vector(map(max, hi, w))
    print("cycles_anchor: imported %d objects in %.2f s, bounds (%.2f %.2f %.2f)..(%.2f %.2f %.2f)" %
          ((len(scene.objects), import_s) + tuple(lo) + tuple(hi)))

    # Materials, rebuilt from the .mtl + JSON (the importer's Principled guesses are replaced).
    mask_images = {}
    for mat in bpy.data.materials:
        name = mat.name.split(".")[0] if mat.name not in mtl else mat.name
        entry = mtl.get(name)
        if entry is None:
            continue
        mat.use_nodes = True
        mat.blend_method = "CLIP"
        nt = mat.node_tree
        nt.nodes.clear()
        if entry["map_d"] or name.startswith("leaf_"):
            img = None
            if entry["map_d"] and not a.opaque_leaves:
                path = os.path.join(a.dir, entry["map_d"])
                if path not in mask_images:
                    mask_images[path] = bpy.data.images.load(path)
                    mask_images[path].colorspace_settings.name = "Non-Color"
                img = mask_images[path]
            build_leaf(nt, entry["Kd"], leaf, img)
        else:
            build_opaque(nt, entry["Kd"], materials.get(name))

    cam_info, sun, sky = info["camera"], info["sun"], info["sky"]
    cam_data = bpy.data.cameras.new("iamatree")
    cam_data.sensor_fit = "VERTICAL"
    cam_data.sensor_height = 24.0
    cam_data.lens = 0.5 * cam_data.sensor_height / math.tan(0.5 * math.radians(cam_info["fov_deg_vertical"]))
    cam_data.clip_start = 1e-3
    cam_data.clip_end = 1e4
    if cam_info.get("aperture_radius", 0.0) > 0.0:
        cam_data.dof.use_dof = True
        cam_data.dof.aperture_fstop = cam_data.lens * 1e-3 / (2.0 * cam_info["aperture_radius"])
        cam_data.dof.focus_distance = cam_info["focus_distance"] or (
            Vector(cam_info["look_at"]) - Vector(cam_info["position"])).length
    cam = bpy.data.objects.new("iamatree_camera", cam_data)
    scene.collection.objects.link(cam)
    cam.matrix_world = look_at_matrix(cam_info["position"], cam_info["look_at"], cam_info["up"])
    scene.camera = cam

    if sun.get("enabled", True):
        e = sun["irradiance_w_m2"]
        strength = max(e)
        light = bpy.data.lights.new("iamatree_sun", type="SUN")
        light.energy = strength
        light.color = [c / strength for c in e] if strength > 0 else (1.0, 1.0, 1.0)
        light.angle = math.radians(sun["angular_diameter_deg"])
        light.cycles.cast_shadow = True
        sun_ob = bpy.data.objects.new("iamatree_sun", light)
        scene.collection.objects.link(sun_ob)
        # A sun lamp shines along its local -Z: point local +Z at the sun.
        sun_ob.rotation_euler = Vector(sun["direction_to_sun"]).to_track_quat("Z", "Y").to_euler()
    build_world(scene, sky)

    render = info.get("render", {})
    depth = int(render.get("max_depth", 8))
    spp = a.spp or int(render.get("spp", 16))
    scene.render.engine = "CYCLES"
    cy = scene.cycles
    cy.device = "CPU"
    cy.samples = spp
    cy.use_adaptive_sampling = False
    cy.use_denoising = False
    cy.seed = a.seed
    cy.max_bounces = max(depth - 1, 0)
    cy.diffuse_bounces = cy.glossy_bounces = cy.transmission_bounces = max(depth - 1, 0)
    cy.volume_bounces = 0
    cy.transparent_max_bounces = 64
    cy.sample_clamp_direct = 0.0
    cy.sample_clamp_indirect = 0.0
    cy.blur_glossy = 0.0
    cy.pixel_filter_type = "BLACKMAN_HARRIS"
    cy.filter_width = 2.0 * float(render.get("filter_radius_px", 1.5))
    scene.render.threads_mode = "FIXED"
    scene.render.threads = a.threads
    scene.render.resolution_x, scene.render.resolution_y = cam_info["resolution"]
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = False
    scene.view_settings.view_transform = "Standard"  # display only; the EXR is scene-linear
    scene.render.image_settings.file_format = "OPEN_EXR"
    scene.render.image_settings.color_depth = "32"
    scene.render.image_settings.exr_codec = "ZIP"
    scene.render.use_stamp = False
    if a.no_render:
        print("cycles: no-render baseline (scene built)")
        return

    t0, c0 = time.perf_counter(), time.process_time()
    bpy.ops.render.render()
    render_s, cpu_s = time.perf_counter() - t0, time.process_time() - c0
    result = bpy.data.images["Render Result"]
    out = a.out or stem + "_cycles.exr"
    result.save_render(out, scene=scene)
    pt_s = sync_s = -1.0
    for k, v in exr_string_attributes(out).items():  # Cycles' own timing stamps
        if k.startswith("cycles.") and k.endswith(".render_time"):
            pt_s = clock_seconds(v)
        elif k.startswith("cycles.") and k.endswith(".synchronization_time"):
            sync_s = clock_seconds(v)
    print("cycles: spp %d seed %d render_s %.3f cpu_s %.3f path_tracing_s %.3f sync_s %.3f -> %s" %
          (spp, a.seed, render_s, cpu_s, pt_s, sync_s, out))


main()
