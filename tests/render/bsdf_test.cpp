// BSDF sampling is consistent with eval/pdf (weight = eval / pdf) and conserves energy; every
// OpenPBR parameter the material parser accepts changes what the BSDF does.
#include "render/path/bsdf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.h"
#include "render/path/materials.h"
#include "scene/material_library.h"
#include "support/test_support.h"

namespace iamatree::render {
namespace {

// Mean sampled weight (the directional albedo, RGB), checking weight == eval/pdf, the returned
// pdf == pdf(), finiteness, and that no sample leaves more energy than the estimate allows.
Vec3 albedo3(const MaterialParams& m, const Vec3f& wo, int n, std::uint64_t seed = 5) {
    const Bsdf b(m, m.base_color, Vec3f(0, 0, 1));
    Rng rng = Rng::for_key(seed, RngPurpose::Test);
    Vec3 sum(0.0);
    for (int i = 0; i < n; ++i) {
        BsdfSample s;
        const float u0 = rng.uniform_float();
        const Vec2f u(rng.uniform_float(), rng.uniform_float());
        if (!b.sample(wo, u0, u, s)) continue;
        const Vec3f e = b.eval(wo, s.wi);
        for (int c = 0; c < 3; ++c) {
            EXPECT_TRUE(std::isfinite(s.weight[c]));
            EXPECT_NEAR(e[c] / s.pdf, s.weight[c], 1e-3f * (1.0f + s.weight[c]));
        }
        EXPECT_NEAR(b.pdf(wo, s.wi), s.pdf, 1e-3f * s.pdf);
        sum += Vec3(s.weight);
    }
    return sum / static_cast<double>(n);
}

TEST(Bsdf, DiffuseAndLeafReturnTheirAlbedo) {
    MaterialParams d;
    d.base_color = Vec3f(0.6f);
    const Vec3f wo = glm::normalize(Vec3f(0.3f, 0.1f, 0.9f));
    EXPECT_NEAR(albedo3(d, wo, 20000, 3).y, 0.6, 1e-3);
    MaterialParams leaf = d;
    leaf.kind = BsdfKind::Leaf;
    leaf.transmission = 0.4f;
    EXPECT_NEAR(albedo3(leaf, wo, 20000, 3).y, 0.6, 1e-3);
}

TEST(Bsdf, LayeredBarkConservesEnergy) {
    MaterialParams m;
    m.kind = BsdfKind::Layered;
    m.base_color = Vec3f(1.0f);
    m.specular_weight = 1.0f;
    m.alpha = 0.3f;
    for (float z : {0.9f, 0.5f, 0.15f}) {
        const Vec3f wo = glm::normalize(Vec3f(std::sqrt(1 - z * z), 0.0f, z));
        const double a = albedo3(m, wo, 40000, 3).y;
        EXPECT_LT(a, 1.03) << z;
        EXPECT_GT(a, 0.6) << z;  // single-scattering GGX loses energy at grazing angles
    }
}

Vec3f dir(float z, float phi = 0.0f) {
    const float s = std::sqrt(std::max(0.0f, 1.0f - z * z));
    return {s * std::cos(phi), s * std::sin(phi), z};
}

// ∫ g(ω) dω over the whole sphere (midpoint rule in θ, φ; 720 × 720).
template <typename T, typename G>
T sphere_integral(G g) {
    const int nt = 720, np = 720;
    T sum(0.0);
    for (int i = 0; i < nt; ++i) {
        const double th = (i + 0.5) * kPi / nt;
        for (int j = 0; j < np; ++j) {
            const double ph = (j + 0.5) * 2.0 * kPi / np;
            const Vec3f wi(static_cast<float>(std::sin(th) * std::cos(ph)),
                           static_cast<float>(std::sin(th) * std::sin(ph)),
                           static_cast<float>(std::cos(th)));
            sum += T(g(wi)) * std::sin(th);
        }
    }
    return sum * ((kPi / nt) * (2.0 * kPi / np));
}

// ∫ pdf dω over the whole sphere.
double pdf_integral(const MaterialParams& m, const Vec3f& wo) {
    const Bsdf b(m, m.base_color, Vec3f(0, 0, 1));
    return sphere_integral<double>(
        [&](const Vec3f& wi) { return static_cast<double>(b.pdf(wo, wi)); });
}

// ∫ f |cosθi| dω over the sphere by quadrature: the directional albedo without sampling.
Vec3 eval_integral(const MaterialParams& m, const Vec3f& wo) {
    const Bsdf b(m, m.base_color, Vec3f(0, 0, 1));
    return sphere_integral<Vec3>([&](const Vec3f& wi) { return Vec3(b.eval(wo, wi)); });
}

MaterialParams metal(float roughness, Vec3f color = Vec3f(1.0f)) {
    MaterialParams m;
    m.kind = BsdfKind::Layered;
    m.base_color = color;
    m.metalness = 1.0f;
    m.alpha = roughness * roughness;
    return m;
}

MaterialParams leaf_with(float spec_weight, float subsurface = 0.0f) {
    MaterialParams m;
    m.kind = BsdfKind::Leaf;
    m.base_color = Vec3f(1.0f);
    m.transmission = 0.4f;
    m.specular_weight = spec_weight;
    m.alpha = 0.45f * 0.45f;
    m.f0 = 0.034f;
    m.subsurface = subsurface;
    return m;
}

// The lobes of every new parameter, one material each (and mixtures).
std::vector<MaterialParams> all_materials() {
    std::vector<MaterialParams> out;
    MaterialParams d;
    d.base_color = Vec3f(0.7f, 0.5f, 0.3f);
    out.push_back(d);
    MaterialParams on = d;
    on.diffuse_roughness = 0.8f;
    out.push_back(on);
    out.push_back(metal(0.3f, Vec3f(0.95f, 0.64f, 0.54f)));
    MaterialParams tinted = metal(0.5f, Vec3f(0.9f, 0.9f, 0.9f));
    tinted.specular_color = Vec3f(1.0f, 0.5f, 0.2f);
    out.push_back(tinted);
    MaterialParams half = metal(0.4f, Vec3f(0.8f, 0.6f, 0.2f));
    half.metalness = 0.5f;
    half.specular_weight = 0.7f;
    half.diffuse_roughness = 0.5f;
    out.push_back(half);
    out.push_back(leaf_with(1.0f));
    out.push_back(leaf_with(0.25f, 0.5f));
    MaterialParams leaf_on = leaf_with(0.5f);
    leaf_on.diffuse_roughness = 1.0f;
    out.push_back(leaf_on);
    MaterialParams solid_ss = d;
    solid_ss.subsurface = 0.6f;
    out.push_back(solid_ss);
    return out;
}

TEST(Bsdf, EverySampledWeightIsEvalOverPdf) {
    int k = 0;
    for (const auto& m : all_materials()) {
        for (float z : {0.95f, 0.5f, 0.1f}) {
            const Vec3 a = albedo3(m, dir(z, 0.3f), 4000, 11 + k);
            for (int c = 0; c < 3; ++c) EXPECT_LT(a[c], 1.03) << "material " << k << " z " << z;
        }
        ++k;
    }
}

TEST(Bsdf, FiniteAtTheHorizonAndForSharpLobes) {
    std::vector<MaterialParams> ms = all_materials();
    for (MaterialParams m : all_materials()) {
        m.alpha = 0.0f;  // specular_roughness 0 (clamped to α = 1e-3)
        ms.push_back(m);
    }
    const float zs[] = {1.0f, 0.5f, 1e-3f, 1e-6f, 1e-9f, 0.0f, -1e-6f};
    for (const auto& m : ms) {
        const Bsdf b(m, m.base_color, Vec3f(0, 0, 1));
        for (float zo : zs)
            for (float zi : zs)
                for (float sign : {1.0f, -1.0f}) {
                    const Vec3f wo = dir(zo, 0.2f), wi = dir(zi * sign, 3.3f);
                    const Vec3f e = b.eval(wo, wi);
                    const float p = b.pdf(wo, wi);
                    for (int c = 0; c < 3; ++c)
                        ASSERT_TRUE(std::isfinite(e[c]) && e[c] >= 0.0f) << zo << " " << zi;
                    ASSERT_TRUE(std::isfinite(p) && p >= 0.0f) << zo << " " << zi;
                    const Vec3f mirror(-wo.x, -wo.y, wo.z);
                    for (int c = 0; c < 3; ++c) ASSERT_TRUE(std::isfinite(b.eval(wo, mirror)[c]));
                    BsdfSample s;
                    for (float u0 : {0.0f, 0.05f, 0.5f, 0.999f})
                        if (b.sample(wo, u0, Vec2f(0.3f, 0.999f), s)) {
                            for (int c = 0; c < 3; ++c) {
                                ASSERT_TRUE(std::isfinite(s.weight[c]) && s.pdf > 0.0f);
                            }
                        }
                }
    }
}

TEST(Bsdf, PdfIntegratesToAtMostOne) {
    int k = 0;
    for (const auto& m : all_materials()) {
        for (float z : {0.9f, 0.3f}) {
            const double p = pdf_integral(m, dir(z));
            EXPECT_LT(p, 1.005) << "material " << k << " z " << z;
            // Only GGX directions below the horizon are lost (a few per cent at most here).
            EXPECT_GT(p, 0.9) << "material " << k << " z " << z;
        }
        ++k;
    }
}

TEST(Bsdf, ReciprocalLobes) {
    // Metal, EON and the dielectric GGX lobe alone (black base) are reciprocal: f(wo,wi) =
    // f(wi,wo).
    MaterialParams on;
    on.base_color = Vec3f(0.9f, 0.5f, 0.2f);
    on.diffuse_roughness = 0.7f;
    MaterialParams tinted = metal(0.4f, Vec3f(0.9f, 0.7f, 0.4f));
    tinted.specular_color = Vec3f(0.5f, 0.8f, 1.0f);
    MaterialParams coat;
    coat.kind = BsdfKind::Layered;
    coat.base_color = Vec3f(0.0f);
    coat.specular_weight = 1.0f;
    coat.alpha = 0.2f;
    Rng rng = Rng::for_key(9, RngPurpose::Test);
    for (const auto& m : {on, tinted, coat}) {
        const Bsdf b(m, m.base_color, Vec3f(0, 0, 1));
        for (int i = 0; i < 200; ++i) {
            const Vec3f a =
                dir(0.05f + 0.95f * rng.uniform_float(), 6.2831853f * rng.uniform_float());
            const Vec3f c =
                dir(0.05f + 0.95f * rng.uniform_float(), 6.2831853f * rng.uniform_float());
            const Vec3f f_ac = b.eval(a, c) / c.z, f_ca = b.eval(c, a) / a.z;
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(f_ac[k], f_ca[k], 1e-4f * (1.0f + f_ac[k]));
        }
    }
}

TEST(Bsdf, MetalWhiteFurnace) {
    // F = 1 everywhere for base_color 1. Single-scattering GGX alone would return only 0.32–0.7
    // at roughness 1 (α = 1); the Kulla–Conty lobe puts the lost energy back, so a white metal
    // reflects 1 at every roughness and angle, within the E(μ, r) table's interpolation (< 1 %).
    for (float r : {0.1f, 0.3f, 0.5f, 0.8f, 1.0f}) {
        for (float z : {0.95f, 0.5f, 0.15f}) {
            const MaterialParams m = metal(r);
            const double a = albedo3(m, dir(z), 20000).y;
            EXPECT_NEAR(a, 1.0, 0.012) << r << " " << z;
            // The sampled albedo agrees with quadrature of eval (independent of the sampler).
            if (r >= 0.5f) {
                EXPECT_NEAR(a, eval_integral(m, dir(z)).y, 0.01) << r << " " << z;
            }
        }
    }
    // A coloured rough metal is more saturated than its F0 (energy that bounces twice is
    // tinted twice) and still below 1.
    const Vec3 gold = albedo3(metal(0.8f, Vec3f(1.0f, 0.7f, 0.3f)), dir(0.7f), 20000);
    EXPECT_LT(gold.x, 1.01);
    EXPECT_LT(gold.z / gold.x, 0.3);
}

TEST(Bsdf, MetalnessChangesTheLook) {
    // base_metalness = 1 with a coloured base: coloured mirror-like reflection, no diffuse.
    const MaterialParams gold = metal(0.2f, Vec3f(1.0f, 0.78f, 0.34f));
    const Bsdf b(gold, gold.base_color, Vec3f(0, 0, 1));
    const Vec3f wo = dir(0.8f, 0.0f);
    const Vec3f mirror(-wo.x, -wo.y, wo.z), off = dir(0.8f, 2.0f);
    EXPECT_GT(b.eval(wo, mirror).g, 100.0f * b.eval(wo, off).g);
    const Vec3 a = albedo3(gold, wo, 20000);
    EXPECT_GT(a.x, 0.95);
    EXPECT_NEAR(a.z / a.x, 0.34, 0.06);  // F0 = base_color at near-normal incidence
    EXPECT_NEAR(b.albedo().y, 0.78f, 1e-5f);
    // Half metal: exactly the average of the two.
    MaterialParams half = gold, dielectric = gold;
    half.metalness = 0.5f;
    dielectric.metalness = 0.0f;
    const Bsdf bh(half, half.base_color, Vec3f(0, 0, 1)),
        bd(dielectric, dielectric.base_color, Vec3f(0, 0, 1));
    for (const Vec3f& wi : {mirror, off}) {
        const Vec3f e = 0.5f * (b.eval(wo, wi) + bd.eval(wo, wi));
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(bh.eval(wo, wi)[c], e[c], 1e-4f * (1.0f + e[c]));
    }
    // specular_color tints the metal near grazing (F82-tint), not at normal incidence.
    MaterialParams tinted = metal(0.3f);
    tinted.specular_color = Vec3f(1.0f, 0.0f, 0.0f);
    const Bsdf bt(tinted, tinted.base_color * 0.5f, Vec3f(0, 0, 1));
    const Vec3f n_in = dir(1.0f), g_in = dir(std::cos(82.0f * 3.14159265f / 180.0f));
    const Vec3f n_r = bt.eval(n_in, n_in), g_r = bt.eval(g_in, Vec3f(-g_in.x, -g_in.y, g_in.z));
    EXPECT_NEAR(n_r.g / n_r.r, 1.0f, 0.02f);
    EXPECT_LT(g_r.g / g_r.r, 0.5f);
}

TEST(Bsdf, LeafCuticleSpecularAddsNoEnergy) {
    const Vec3f wo = dir(0.7f);
    const MaterialParams plain = leaf_with(0.0f), waxy = leaf_with(1.0f);
    const Bsdf bp(plain, plain.base_color, Vec3f(0, 0, 1)),
        bw(waxy, waxy.base_color, Vec3f(0, 0, 1));
    const Vec3f mirror(-wo.x, -wo.y, wo.z), behind(0.0f, 0.0f, -1.0f);
    EXPECT_GT(bw.eval(wo, mirror).g, 1.2f * bp.eval(wo, mirror).g);  // a highlight
    EXPECT_LT(bw.eval(wo, behind).g, bp.eval(wo, behind).g);         // transmission scaled down
    // No gain; the loss is the layering approximation (the sheet is scaled by 1 - w_s F(cosθo),
    // more than the GGX lobe reflects), largest at grazing view.
    for (float z : {0.95f, 0.5f, 0.15f}) {
        const double a = albedo3(waxy, dir(z), 40000).y;
        EXPECT_LT(a, 1.01) << z;
        EXPECT_GT(a, z > 0.4f ? 0.9 : 0.65) << z;
    }
    EXPECT_NEAR(albedo3(plain, wo, 20000).y, 1.0, 1e-3);
}

TEST(Bsdf, ThinWalledSubsurfaceIsDiffuseTransmission) {
    MaterialParams m = leaf_with(0.0f, 1.0f);
    m.subsurface_color = Vec3f(0.6f, 0.5f, 0.4f);
    const Bsdf b(m, Vec3f(0.2f, 0.9f, 0.1f), Vec3f(0, 0, 1));
    const Vec3f wo = dir(0.6f), up = dir(0.5f, 1.0f), down(0.0f, 0.6f, -0.8f);
    EXPECT_EQ(b.eval(wo, up), Vec3f(0.0f));
    const Vec3f t = b.eval(wo, down);
    EXPECT_NEAR(t.r, 0.6f * 0.8f / 3.14159265f, 1e-5f);
    EXPECT_NEAR(t.b, 0.4f * 0.8f / 3.14159265f, 1e-5f);
    // Half subsurface: half the sheet, plus half the subsurface transmission.
    MaterialParams h = leaf_with(0.0f, 0.5f);
    h.subsurface_color = Vec3f(0.6f);
    const Vec3 a = albedo3(h, wo, 20000);
    EXPECT_NEAR(a.y, 0.5 * 1.0 + 0.5 * 0.6, 2e-3);
}

TEST(Bsdf, SolidSubsurfaceIsDiffuseInSubsurfaceColor) {
    MaterialParams m;
    m.base_color = Vec3f(0.1f);
    m.subsurface = 1.0f;
    m.subsurface_color = Vec3f(0.7f, 0.4f, 0.2f);
    const Vec3 a = albedo3(m, dir(0.5f), 20000);
    EXPECT_NEAR(a.x, 0.7, 2e-3);
    EXPECT_NEAR(a.z, 0.2, 2e-3);
}

TEST(Bsdf, DiffuseRoughnessIsEnergyPreservingOrenNayar) {
    MaterialParams white;
    white.base_color = Vec3f(1.0f);
    MaterialParams rough = white;
    rough.diffuse_roughness = 1.0f;
    for (float z : {0.95f, 0.5f, 0.15f}) {
        // EON: a white rough diffuse surface still reflects everything (fitted albedo, ~1 %).
        EXPECT_NEAR(albedo3(rough, dir(z), 40000).y, 1.0, 0.015) << z;
    }
    // Rough diffuse is flatter: back-scattering (towards the light) beats forward scattering.
    const Bsdf b(rough, rough.base_color, Vec3f(0, 0, 1)),
        l(white, white.base_color, Vec3f(0, 0, 1));
    const Vec3f wo = dir(0.3f, 0.0f), back = dir(0.3f, 0.0f), fwd = dir(0.3f, 3.14159265f);
    EXPECT_GT(b.eval(wo, back).g, 1.5f * b.eval(wo, fwd).g);
    EXPECT_NEAR(l.eval(wo, back).g, l.eval(wo, fwd).g, 1e-6f);
    // A dark rough surface is darker than ρ (its interreflections are absorbed: ρ_ms ∝ ρ²), and
    // σ = 0 is exactly Lambert.
    MaterialParams dark = rough;
    dark.base_color = Vec3f(0.2f);
    const double ad = albedo3(dark, dir(0.7f), 20000).y;
    EXPECT_GT(ad, 0.15);
    EXPECT_LT(ad, 0.2);
    MaterialParams zero = white;
    zero.diffuse_roughness = 0.0f;
    EXPECT_EQ(Bsdf(zero, zero.base_color, Vec3f(0, 0, 1)).eval(wo, fwd), l.eval(wo, fwd));
}

TEST(MaterialParams, OpenPbrParametersReachTheBsdf) {
    scene::Material m;
    m.base_metalness = 1.0;
    m.base_diffuse_roughness = 0.5;
    m.subsurface_weight = 0.3;
    m.subsurface_color = {0.1, 0.2, 0.3};
    const MaterialParams p = material_params(m);
    EXPECT_EQ(p.kind, BsdfKind::Layered);  // metal makes a Diffuse material Layered
    EXPECT_FLOAT_EQ(p.metalness, 1.0f);
    EXPECT_FLOAT_EQ(p.diffuse_roughness, 0.5f);
    EXPECT_FLOAT_EQ(p.subsurface, 0.3f);
    EXPECT_FLOAT_EQ(p.subsurface_color.b, 0.3f);
    scene::Material leaf;
    leaf.geometry_thin_walled = true;
    leaf.specular_weight = 0.25;
    EXPECT_EQ(material_params(leaf).kind, BsdfKind::Leaf);
    EXPECT_FLOAT_EQ(material_params(leaf).specular_weight, 0.25f);
}

TEST(MaterialParams, RepositoryMaterialsConserveEnergyAndLeavesHaveTheirCuticle) {
    for (const char* name : {"bark", "leaf", "ground"}) {
        const scene::Material mat = scene::load_material_file(
            (test::source_dir() / "materials" / (std::string(name) + ".toml")).string());
        MaterialParams p = material_params(mat);
        p.base_color = Vec3f(1.0f);  // the brightest per-leaf albedo a palette could give
        for (float z : {0.9f, 0.4f, 0.1f}) {
            const Vec3 a = albedo3(p, dir(z), 20000);
            for (int c = 0; c < 3; ++c) EXPECT_LT(a[c], 1.01) << name << " " << z;
        }
        if (std::string(name) == "leaf") {
            EXPECT_EQ(p.kind, BsdfKind::Leaf);
            EXPECT_GT(p.specular_weight, 0.0f);  // leaf.toml's waxy layer is rendered
        }
    }
}

}  // namespace
}  // namespace iamatree::render
