#include "render/raster/raster_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "scene/camera_projection.h"
#include "scene/part_materials.h"
#include "scene/performer_mesh.h"
#include "scene/tessellate.h"

namespace iamatree::render::raster {

ShadingMaterial shading_material(const scene::Material& m) {
    ShadingMaterial s;
    s.albedo = Vec3f(m.base_color * m.base_weight);
    s.base_weight = static_cast<float>(m.base_weight);
    s.specular = Vec3f(m.specular_color * m.specular_weight);
    const double r = (m.specular_ior - 1.0) / (m.specular_ior + 1.0);
    s.f0 = static_cast<float>(r * r);
    const double alpha = std::max(m.specular_roughness * m.specular_roughness, 1e-3);
    s.shininess = static_cast<float>(std::max(2.0 / (alpha * alpha) - 2.0, 1.0));
    s.transmission = m.geometry_thin_walled ? static_cast<float>(m.transmission_weight) : 0.0f;
    s.transmission_color = Vec3f(m.transmission_color);
    return s;
}

MaskTexture mask_texture(const image::FloatImage& img) {
    MaskTexture m{img.width, img.height, image::opacity_bits(img), {}};
    m.bounds = image::opacity_uv_bounds(m.texels, m.width, m.height);
    return m;
}

RasterMaterials raster_materials(const scene::Scene& scene) {
    RasterMaterials out;
    std::vector<std::string> names;
    auto resolve = [&](const std::string& name, bool leaf) -> int {
        for (std::size_t i = 0; i < names.size(); ++i)
            if (names[i] == name) return static_cast<int>(i);
        const scene::Material m = scene::resolve_material(scene, name);
        ShadingMaterial s = shading_material(m);
        if (leaf && !m.opacity_mask.empty()) {
            out.masks.push_back(mask_texture(image::read_float_image(m.opacity_mask)));
            s.mask = static_cast<int>(out.masks.size()) - 1;
        }
        names.push_back(name);
        out.table.push_back(s);
        return static_cast<int>(out.table.size()) - 1;
    };
    resolve(scene.ground.material, false);  // [0]
    for (const auto& tree : scene.trees) {
        out.bark.push_back(resolve(tree.bark_material, false));
        out.leaf.push_back(resolve(tree.leaf_material, true));
    }
    out.bark.push_back(resolve("bark", false));
    out.leaf.push_back(resolve("leaf", true));
    for (const auto& performer : scene.performers)
        out.performer.push_back(resolve(performer.material, false));
    out.performer.push_back(resolve("performer", false));
    if (out.table.size() > static_cast<std::size_t>(kMaxMaterials))
        throw_input_error(SourceLoc{scene.file}, "the raster renderer draws at most " +
                                                     std::to_string(kMaxMaterials) +
                                                     " distinct materials (the scene uses " +
                                                     std::to_string(out.table.size()) + ")");
    return out;
}

namespace {
int per_tree(const std::vector<int>& v, int tree) {
    const std::size_t t = tree >= 0 ? static_cast<std::size_t>(tree) : v.size() - 1;
    return t < v.size() ? v[t] : v.back();
}

void append(const scene::Mesh& part, int material, RasterMesh& out) {
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (std::size_t i = 0; i < part.positions.size(); ++i)
        out.vertices.push_back({part.positions[i], part.normals[i], material});
    for (const auto& t : part.triangles) {
        out.indices.push_back(base + t.x);
        out.indices.push_back(base + t.y);
        out.indices.push_back(base + t.z);
    }
}
}  // namespace

RasterMesh raster_mesh(const scene::Scene& scene, const scene::FrameGeometry& geometry,
                       const RasterMaterials& materials) {
    RasterMesh out;
    const scene::TessellationOptions options;
    for (std::size_t t = 0; t < geometry.trees.size(); ++t) {
        const int bark = per_tree(materials.bark, static_cast<int>(t));
        scene::Mesh mesh;
        scene::tessellate_trunk(geometry.trees[t].trunk, options, mesh);
        for (const auto& b : geometry.trees[t].branches) scene::tessellate_branch(b, options, mesh);
        append(mesh, bark, out);
    }
    for (std::size_t p = 0; p < geometry.performers.size(); ++p) {
        scene::Mesh mesh;
        scene::tessellate_performer(geometry.performers[p], options, mesh);
        append(mesh, per_tree(materials.performer, static_cast<int>(p)), out);
    }
    out.bark_vertex_count = out.vertices.size();
    out.bark_index_count = out.indices.size();
    if (scene.ground.enabled) {
        const auto h = static_cast<float>(scene.ground.height);
        const auto s = static_cast<float>(scene.ground.size);
        scene::Mesh g;
        g.positions = {{-s, -s, h}, {s, -s, h}, {s, s, h}, {-s, s, h}};
        g.normals.assign(4, Vec3f(0.0f, 0.0f, 1.0f));
        g.triangles = {{0, 1, 2}, {0, 2, 3}};
        append(g, 0, out);
    }
    return out;
}

RasterLeaves raster_leaves(const scene::Scene& scene, const scene::FrameGeometry& geometry,
                           const RasterMaterials& materials) {
    RasterLeaves out;
    const scene::CameraFrame cam = scene::camera_frame(scene.camera);
    const Vec3f eye(cam.position), forward(cam.forward);
    struct Key {
        int mask;
        float depth;  // of the quad's centre along the view axis
    };
    std::vector<Key> keys;
    std::vector<LeafInstance> unsorted;
    unsorted.reserve(geometry.leaves.size());
    keys.reserve(geometry.leaves.size());
    for (const auto& leaf : geometry.leaves) {
        if (leaf.tree < 0) throw_internal_error("leaf with a negative tree index");
        const scene::LeafQuad q = scene::leaf_quad(leaf, scene.camera);
        const int material = per_tree(materials.leaf, leaf.tree);
        const ShadingMaterial& m = materials.table[static_cast<std::size_t>(material)];
        unsorted.push_back({q.corners[0], q.corners[1] - q.corners[0], q.corners[3] - q.corners[0],
                            leaf.albedo * m.base_weight, material});
        const Vec3f centre = 0.5f * (q.corners[0] + q.corners[2]);
        const float depth = glm::dot(centre - eye, forward);
        keys.push_back({m.mask, std::isfinite(depth) ? depth : std::numeric_limits<float>::max()});
    }
    // By mask (one draw call each), then nearest first; ties keep the frame's order, so the
    // order (and the image) does not depend on anything but the frame.
    out.source.resize(unsorted.size());
    for (std::size_t i = 0; i < out.source.size(); ++i) out.source[i] = i;
    std::stable_sort(out.source.begin(), out.source.end(), [&](std::size_t a, std::size_t b) {
        if (keys[a].mask != keys[b].mask) return keys[a].mask < keys[b].mask;
        return keys[a].depth < keys[b].depth;
    });
    out.instances.reserve(unsorted.size());
    for (std::size_t i : out.source) {
        if (out.batches.empty() || out.batches.back().mask != keys[i].mask)
            out.batches.push_back({keys[i].mask, out.instances.size(), 0});
        ++out.batches.back().count;
        out.instances.push_back(unsorted[i]);
    }
    return out;
}

Lights raster_lights(const scene::Scene& scene) {
    Lights l;
    if (scene.sun.enabled) {
        const double len = glm::length(scene.sun.direction);
        if (!(len > 0.0))
            throw_input_error(SourceLoc{scene.file}, "sun.direction must be non-zero");
        l.sun_direction = Vec3f(scene.sun.direction / len);
        l.sun_irradiance = Vec3f(scene.sun.irradiance);
    }
    const auto& sky = scene.sky;
    if (!std::isfinite(sky.intensity) || sky.intensity < 0.0)
        throw_input_error(SourceLoc{scene.file}, "sky.intensity must be finite and >= 0");
    const auto k = static_cast<float>(sky.intensity);
    if (sky.type == scene::SkyType::Gradient) {
        l.gradient = true;
        l.zenith = Vec3f(sky.zenith) * k;
        l.horizon = Vec3f(sky.horizon) * k;
        l.ground = Vec3f(sky.ground) * k;
        l.sky_up = l.horizon + (l.zenith - l.horizon) * (2.0f / 3.0f);
        l.sky_down = l.ground;
    } else if (sky.type == scene::SkyType::Environment) {
        const image::FloatImage env = image::read_float_image(sky.environment);
        glm::dvec3 sum(0.0);
        for (int y = 0; y < env.height; ++y)
            for (int x = 0; x < env.width; ++x)
                for (int c = 0; c < 3; ++c) sum[c] += env.at(x, y, std::min(c, env.channels - 1));
        const double n = std::max(1.0, static_cast<double>(env.width) * env.height);
        l.constant = Vec3f(sum / n) * k;
        l.sky_up = l.sky_down = l.constant;
    } else {
        l.constant = Vec3f(sky.constant) * k;
        l.sky_up = l.sky_down = l.constant;
    }
    return l;
}

Bounds shadow_caster_bounds(const RasterMesh& mesh, const RasterLeaves& leaves,
                            const Mat4f& to_frame) {
    Bounds b;
    auto add = [&](const Vec3f& world) {
        const Vec3f p(to_frame * Vec4f(world, 1.0f));
        b.lo = glm::min(b.lo, p);
        b.hi = glm::max(b.hi, p);
    };
    for (std::size_t i = 0; i < mesh.bark_vertex_count; ++i) add(mesh.vertices[i].position);
    for (const auto& l : leaves.instances) {
        add(l.corner0);
        add(l.corner0 + l.edge_u + l.edge_v);
        add(l.corner0 + l.edge_u);
        add(l.corner0 + l.edge_v);
    }
    return b;
}

}  // namespace iamatree::render::raster
