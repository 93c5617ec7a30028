// BSDF sampling is consistent with eval/pdf (weight = eval / pdf) and conserves energy.
#include <gtest/gtest.h>

#include "core/rng.h"
#include "render/path/bsdf.h"

namespace iamatree::render {
namespace {

double albedo_estimate(const MaterialParams& m, const Vec3f& wo, int n) {
    const Bsdf b(m, m.base_color, Vec3f(0, 0, 1));
    Rng rng = Rng::for_key(3, RngPurpose::Test);
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        BsdfSample s;
        const float u0 = rng.uniform_float();
        const Vec2f u(rng.uniform_float(), rng.uniform_float());
        if (!b.sample(wo, u0, u, s)) continue;
        const Vec3f e = b.eval(wo, s.wi);
        EXPECT_NEAR(e.g / s.pdf, s.weight.g, 1e-3f * (1.0f + s.weight.g));
        EXPECT_NEAR(b.pdf(wo, s.wi), s.pdf, 1e-3f * s.pdf);
        sum += s.weight.g;
    }
    return sum / n;
}

TEST(Bsdf, DiffuseAndLeafReturnTheirAlbedo) {
    MaterialParams d;
    d.base_color = Vec3f(0.6f);
    const Vec3f wo = glm::normalize(Vec3f(0.3f, 0.1f, 0.9f));
    EXPECT_NEAR(albedo_estimate(d, wo, 20000), 0.6, 1e-3);
    MaterialParams leaf = d;
    leaf.kind = BsdfKind::Leaf;
    leaf.transmission = 0.4f;
    EXPECT_NEAR(albedo_estimate(leaf, wo, 20000), 0.6, 1e-3);
}

TEST(Bsdf, LayeredBarkConservesEnergy) {
    MaterialParams m;
    m.kind = BsdfKind::Layered;
    m.base_color = Vec3f(1.0f);
    m.specular_weight = 1.0f;
    m.alpha = 0.3f;
    for (float z : {0.9f, 0.5f, 0.15f}) {
        const Vec3f wo = glm::normalize(Vec3f(std::sqrt(1 - z * z), 0.0f, z));
        const double a = albedo_estimate(m, wo, 40000);
        EXPECT_LT(a, 1.03) << z;
        EXPECT_GT(a, 0.6) << z;  // single-scattering GGX loses energy at grazing angles
    }
}

}  // namespace
}  // namespace iamatree::render
