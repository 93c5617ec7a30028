#include "export/exporters.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace fs = std::filesystem;

namespace iamatree::exporter {
namespace {

// Leaf albedo quantised to 1/32 steps so leaves share a few dozen materials instead of one each.
using ColorKey = std::array<int, 3>;
ColorKey color_key(const Vec3f& c) {
    auto q = [](float v) { return std::clamp(static_cast<int>(std::lround(v * 32.0f)), 0, 32); };
    return {q(c.x), q(c.y), q(c.z)};
}
Vec3f key_color(const ColorKey& k) { return Vec3f(k[0], k[1], k[2]) / 32.0f; }
std::string key_name(const ColorKey& k) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "leaf_%02d_%02d_%02d", k[0], k[1], k[2]);
    return buf;
}

std::string f3(const Vec3& v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.6g %.6g %.6g", v.x, v.y, v.z);
    return buf;
}
std::string f3(const Vec3f& v) { return f3(Vec3(v)); }

// Bark meshes, one per tree (trunk + branches).
std::vector<scene::Mesh> bark_meshes(const scene::FrameGeometry& g,
                                     const scene::TessellationOptions& o) {
    std::vector<scene::Mesh> meshes;
    for (const auto& tree : g.trees) {
        scene::Mesh m;
        scene::tessellate_trunk(tree.trunk, o, m);
        for (const auto& b : tree.branches) scene::tessellate_branch(b, o, m);
        meshes.push_back(std::move(m));
    }
    return meshes;
}

const scene::Material* material_or_null(const scene::Scene& s, const std::string& name) {
    const int i = s.material_index(name);
    return i >= 0 ? &s.materials[i] : nullptr;
}

Vec3 base_color(const scene::Scene& s, const std::string& name, const Vec3& def) {
    const auto* m = material_or_null(s, name);
    return m ? m->base_color * m->base_weight : def;
}

// Ground square corners (z = height), counter-clockwise seen from above.
std::array<Vec3, 4> ground_corners(const scene::Ground& g) {
    const double h = g.size;
    return {Vec3(-h, -h, g.height), Vec3(h, -h, g.height), Vec3(h, h, g.height),
            Vec3(-h, h, g.height)};
}

// The OpenPBR parameters the .mtl cannot hold (bark's GGX layer, the leaves' thin-walled
// transmission), so another renderer can rebuild the same materials (bench/cycles_anchor.py).
nlohmann::json materials_json(const scene::Scene& s) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& m : s.materials) {
        out[m.name] = {
            {"base_weight", m.base_weight},
            {"base_color", {m.base_color.x, m.base_color.y, m.base_color.z}},
            {"base_metalness", m.base_metalness},
            {"base_diffuse_roughness", m.base_diffuse_roughness},
            {"specular_weight", m.specular_weight},
            {"specular_color", {m.specular_color.x, m.specular_color.y, m.specular_color.z}},
            {"specular_roughness", m.specular_roughness},
            {"specular_ior", m.specular_ior},
            {"transmission_weight", m.transmission_weight},
            {"transmission_color",
             {m.transmission_color.x, m.transmission_color.y, m.transmission_color.z}},
            {"subsurface_weight", m.subsurface_weight},
            {"subsurface_color",
             {m.subsurface_color.x, m.subsurface_color.y, m.subsurface_color.z}},
            {"subsurface_radius", m.subsurface_radius},
            {"geometry_thin_walled", m.geometry_thin_walled},
            {"geometry_opacity", m.geometry_opacity}};
    }
    return out;
}

nlohmann::json camera_lights_json(const scene::Scene& s) {
    const auto& c = s.camera;
    return {
        {"frame_of_reference", "right-handed, Z up, metres"},
        {"camera",
         {{"position", {c.position.x, c.position.y, c.position.z}},
          {"look_at", {c.look_at.x, c.look_at.y, c.look_at.z}},
          {"up", {c.up.x, c.up.y, c.up.z}},
          {"fov_deg_vertical", c.fov_deg},
          {"aperture_radius", c.aperture_radius},
          {"focus_distance", c.focus_distance},
          {"resolution", {s.render.width, s.render.height}}}},
        {"sun",
         {{"enabled", s.sun.enabled},
          {"direction_to_sun", {s.sun.direction.x, s.sun.direction.y, s.sun.direction.z}},
          {"angular_diameter_deg", s.sun.angular_diameter_deg},
          {"irradiance_w_m2", {s.sun.irradiance.x, s.sun.irradiance.y, s.sun.irradiance.z}}}},
        {"sky",
         {{"type", std::string(enum_name(s.sky.type))},
          {"zenith", {s.sky.zenith.x, s.sky.zenith.y, s.sky.zenith.z}},
          {"horizon", {s.sky.horizon.x, s.sky.horizon.y, s.sky.horizon.z}},
          {"ground", {s.sky.ground.x, s.sky.ground.y, s.sky.ground.z}},
          {"constant", {s.sky.constant.x, s.sky.constant.y, s.sky.constant.z}},
          {"environment", s.sky.environment},
          {"intensity", s.sky.intensity}}},
        {"render",
         {{"spp", s.render.spp},
          {"max_depth", s.render.max_depth},
          {"filter", std::string(enum_name(s.render.filter))},
          {"filter_radius_px", s.render.filter_radius_px}}},
        {"materials", materials_json(s)},
        {"leaf_material", s.trees.empty() ? std::string("leaf")
                                          : s.trees[0].leaf_material},  // of every leaf_* group
    };
}

// The leaf mask copied beside the export (OBJ map_d), or "" if there is none.
std::string copy_leaf_mask(const scene::Scene& s, const std::string& dir) {
    for (const auto& m : s.materials) {
        if (!m.opacity_mask.empty() && fs::exists(m.opacity_mask)) {
            const fs::path target = fs::path(dir) / fs::path(m.opacity_mask).filename();
            write_file_atomically(target, read_file(m.opacity_mask));
            return target.filename().string();
        }
    }
    return "";
}

}  // namespace

ExportResult export_obj(const scene::Scene& s, const scene::FrameGeometry& g,
                        const scene::TessellationOptions& o, const std::string& dir,
                        const std::string& stem) {
    ExportResult result;
    fs::create_directories(dir);
    const std::string mask = copy_leaf_mask(s, dir);
    std::ostringstream obj, mtl;
    obj << "# iamatree export: frame " << g.frame << " of " << s.file << "\n"
        << "# right-handed, Z up, metres (Blender: import with Up = Z, Forward = Y)\n"
        << "mtllib " << stem << ".mtl\n";
    std::size_t base = 1;  // OBJ indices are 1-based and global
    const auto bark = bark_meshes(g, o);
    std::map<std::string, bool> used_materials;
    for (std::size_t t = 0; t < bark.size(); ++t) {
        const auto& m = bark[t];
        const std::string mat = t < s.trees.size() ? s.trees[t].bark_material : "bark";
        used_materials[mat] = true;
        obj << "o tree" << t << "_bark\nusemtl " << mat << "\n";
        for (const auto& p : m.positions) obj << "v " << f3(p) << "\n";
        for (const auto& n : m.normals) obj << "vn " << f3(n) << "\n";
        for (const auto& tri : m.triangles) {
            obj << "f";
            for (int k = 0; k < 3; ++k) obj << " " << base + tri[k] << "//" << base + tri[k];
            obj << "\n";
        }
        base += m.positions.size();
        result.triangles += m.triangles.size();
    }
    // Leaves: quads grouped by quantised colour; uvs for the mask.
    obj << "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n";
    std::map<ColorKey, std::vector<const scene::LeafGeometry*>> by_color;
    for (const auto& leaf : g.leaves) by_color[color_key(leaf.albedo)].push_back(&leaf);
    obj << "o leaves\n";
    for (const auto& [key, leaves] : by_color) {
        obj << "usemtl " << key_name(key) << "\n";
        for (const auto* leaf : leaves) {
            const scene::LeafQuad q = scene::leaf_quad(*leaf, s.camera);
            for (const auto& c : q.corners) obj << "v " << f3(c) << "\n";
            obj << "f " << base << "/1 " << base + 1 << "/2 " << base + 2 << "/3 " << base + 3
                << "/4\n";
            base += 4;
            ++result.leaves;
        }
    }
    if (s.ground.enabled) {
        used_materials[s.ground.material] = true;
        obj << "o ground\nusemtl " << s.ground.material << "\n";
        for (const auto& c : ground_corners(s.ground)) obj << "v " << f3(c) << "\n";
        obj << "f " << base << " " << base + 1 << " " << base + 2 << " " << base + 3 << "\n";
        base += 4;
    }

    mtl << "# iamatree export: base_color of each material (linear Rec.709) as Kd\n";
    for (const auto& [name, _] : used_materials) {
        const auto* m = material_or_null(s, name);
        const Vec3 kd = m ? m->base_color * m->base_weight : Vec3(0.5);
        mtl << "newmtl " << name << "\nKd " << f3(kd) << "\nKs 0 0 0\nd 1\nillum 1\n\n";
    }
    const std::string leaf_mat = s.trees.empty() ? "leaf" : s.trees[0].leaf_material;
    const auto* lm = material_or_null(s, leaf_mat);
    for (const auto& [key, _] : by_color) {
        mtl << "newmtl " << key_name(key) << "\nKd " << f3(key_color(key))
            << "\nKs 0 0 0\nd 1\nillum 1\n";
        if (lm && lm->transmission_weight > 0)
            mtl << "# thin-walled, transmission_weight " << lm->transmission_weight << "\n";
        if (!mask.empty()) mtl << "map_d " << mask << "\n";
        mtl << "\n";
    }
    write_file_atomically(fs::path(dir) / (stem + ".mtl"), mtl.str());
    write_file_atomically(fs::path(dir) / (stem + ".camera.json"),
                          camera_lights_json(s).dump(2) + "\n");
    result.main_file = (fs::path(dir) / (stem + ".obj")).string();
    write_file_atomically(result.main_file, obj.str());
    return result;
}

ExportResult export_embree_xml(const scene::Scene& s, const scene::FrameGeometry& g,
                               const scene::TessellationOptions& o, const std::string& dir,
                               const std::string& stem) {
    ExportResult result;
    fs::create_directories(dir);
    std::ostringstream x;
    auto material = [&](const Vec3& kd) {
        x << "      <material>\n        <code>\"OBJ\"</code>\n        <parameters>\n"
          << "          <float3 name=\"Kd\">" << f3(kd) << "</float3>\n"
          << "          <float3 name=\"Ks\">0 0 0</float3>\n"
          << "        </parameters>\n      </material>\n";
    };
    x << "<?xml version=\"1.0\"?>\n<!-- iamatree export: frame " << g.frame << " of " << s.file
      << "; right-handed, Z up, metres; leaves opaque (no alpha mask) -->\n<scene>\n"
      << "  <PerspectiveCamera name=\"iamatree\" from=\"" << f3(s.camera.position) << "\" to=\""
      << f3(s.camera.look_at) << "\" up=\"" << f3(s.camera.up) << "\" fov=\"" << s.camera.fov_deg
      << "\"/>\n"
      << "  <Group>\n";
    const auto bark = bark_meshes(g, o);
    for (std::size_t t = 0; t < bark.size(); ++t) {
        const auto& m = bark[t];
        x << "    <TriangleMesh>\n      <positions>\n";
        for (const auto& p : m.positions) x << "        " << f3(p) << "\n";
        x << "      </positions>\n      <normals>\n";
        for (const auto& n : m.normals) x << "        " << f3(n) << "\n";
        x << "      </normals>\n      <triangles>\n";
        for (const auto& tri : m.triangles)
            x << "        " << tri[0] << " " << tri[1] << " " << tri[2] << "\n";
        x << "      </triangles>\n";
        material(base_color(s, t < s.trees.size() ? s.trees[t].bark_material : "bark", Vec3(0.2)));
        x << "    </TriangleMesh>\n";
        result.triangles += m.triangles.size();
    }
    std::map<ColorKey, std::vector<const scene::LeafGeometry*>> by_color;
    for (const auto& leaf : g.leaves) by_color[color_key(leaf.albedo)].push_back(&leaf);
    for (const auto& [key, leaves] : by_color) {
        x << "    <QuadMesh>\n      <positions>\n";
        for (const auto* leaf : leaves) {
            const scene::LeafQuad q = scene::leaf_quad(*leaf, s.camera);
            for (const auto& c : q.corners) x << "        " << f3(c) << "\n";
            ++result.leaves;
        }
        x << "      </positions>\n      <indices>\n";
        for (std::size_t i = 0; i < leaves.size(); ++i)
            x << "        " << 4 * i << " " << 4 * i + 1 << " " << 4 * i + 2 << " " << 4 * i + 3
              << "\n";
        x << "      </indices>\n";
        material(Vec3(key_color(key)));
        x << "    </QuadMesh>\n";
    }
    if (s.ground.enabled) {
        x << "    <QuadMesh>\n      <positions>\n";
        for (const auto& c : ground_corners(s.ground)) x << "        " << f3(c) << "\n";
        x << "      </positions>\n      <indices>\n        0 1 2 3\n      </indices>\n";
        material(base_color(s, s.ground.material, Vec3(0.2)));
        x << "    </QuadMesh>\n";
    }
    x << "  </Group>\n</scene>\n";
    result.main_file = (fs::path(dir) / (stem + ".xml")).string();
    write_file_atomically(result.main_file, x.str());

    // The .ecs holds command-line options for the tutorials: scene, camera, lights.
    std::ostringstream ecs;
    const auto& c = s.camera;
    ecs << "-i " << stem << ".xml\n"
        << "--vp " << f3(c.position) << " --vi " << f3(c.look_at) << " --vu " << f3(c.up)
        << " --fov " << c.fov_deg << " --righthanded\n";
    if (s.sun.enabled) {
        // --distantlight wants the direction light travels (from the sun), its radiance and the
        // cone's HALF angle [deg] (checked: a white plane under it renders E·ρ/π). Radiance of a
        // disc of half-angle a with irradiance E: L = E / (2π (1 - cos a)).
        const double half_deg = std::max(0.5 * s.sun.angular_diameter_deg, 0.01);
        const double solid = 2.0 * kPi * (1.0 - std::cos(half_deg * kPi / 180.0));
        ecs << "--distantlight " << f3(-s.sun.direction) << " " << f3(s.sun.irradiance / solid)
            << " " << half_deg << "\n";
    }
    // The tutorial's sky is uniform: use the mean of the gradient's zenith and horizon (or the
    // constant sky), times intensity. Its pathtracer counts an ambient light twice once paths
    // have more than one vertex (light sample + BSDF-sampled escape, no MIS): measured, a white
    // plane under --ambientlight 0.3 renders 0.30 at --max-path-length 1 and 0.60 at 2..8. So
    // the .ecs passes half the radiance, which renders the sky's true contribution.
    Vec3 sky = s.sky.type == scene::SkyType::Gradient ? 0.5 * (s.sky.zenith + s.sky.horizon)
                                                      : s.sky.constant;
    ecs << "--ambientlight " << f3(0.5 * sky * s.sky.intensity) << "\n"
        << "--size " << s.render.width << " " << s.render.height << "\n"
        << "--spp " << s.render.spp << " --max-path-length " << s.render.max_depth << "\n";
    write_file_atomically(fs::path(dir) / (stem + ".ecs"), ecs.str());
    return result;
}

}  // namespace iamatree::exporter
