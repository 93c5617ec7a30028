#include "scene/scene_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "scene/material_library.h"
#include "support/test_support.h"

namespace fs = std::filesystem;

namespace iamatree::scene {
namespace {

fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
    fs::create_directories((dir / name).parent_path());
    std::ofstream(dir / name) << text;
    return dir / name;
}

// Expects load_scene to fail with an input error whose text contains every `parts`.
void expect_error(const fs::path& scene, const std::vector<std::string>& parts,
                  const std::vector<std::string>& defines = {}) {
    try {
        load_scene(scene.string(), defines);
        ADD_FAILURE() << "loaded " << scene;
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input);
        for (const auto& p : parts)
            EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
    }
}

const char* kScene = R"(# a scene without trees
[camera]
position = [0, -4, 1]
look_at = [0, 0, 1]
fov_deg = 35

[sun]
elevation_deg = 30
azimuth_deg = 90
irradiance = [2, 2, 1.5]

[sky]
type = "constant"
constant = [0.5, 0.5, 0.5]

[render]
width = 64
height = 48
spp = 4
frames = "1-10x3"
)";

TEST(SceneFile, LoadsTheRenderingHalf) {
    const fs::path dir = test::temp_dir();
    const Scene s = load_scene(write(dir, "a.toml", kScene).string());
    EXPECT_EQ(s.camera.fov_deg, 35.0);
    EXPECT_EQ(s.render.width, 64);
    EXPECT_EQ(s.render.spp, 4);
    EXPECT_EQ(s.render.frames, "1-10x3");
    EXPECT_NEAR(s.sun.direction.y, std::cos(kPi / 6), 1e-12);
    EXPECT_NEAR(s.sun.direction.z, 0.5, 1e-12);
    EXPECT_EQ(s.sun.irradiance, Vec3(2, 2, 1.5));
    EXPECT_EQ(s.sky.type, SkyType::Constant);
    EXPECT_EQ(s.output, (fs::current_path() / "output/a.exr").lexically_normal().string());
    EXPECT_EQ(s.dir, dir.lexically_normal().string());
    // The ground's material comes from the embedded library.
    ASSERT_GE(s.material_index("ground"), 0);
    EXPECT_EQ(s.material_index("nope"), -1);
    EXPECT_EQ(s.hash.size(), 16u);
}

TEST(SceneFile, DefinesOverrideAnyValue) {
    const fs::path dir = test::temp_dir();
    const fs::path f = write(dir, "a.toml", kScene);
    const Scene s =
        load_scene(f.string(), {"render.spp=16", "camera.fov_deg=30", "render.view=srgb",
                                "ground.enabled=false", "camera.position=[1, -5, 2]",
                                "output=//out/x.####.exr"});
    EXPECT_EQ(s.render.spp, 16);
    EXPECT_EQ(s.camera.fov_deg, 30.0);
    EXPECT_EQ(s.render.view, image::ViewKind::Srgb);
    EXPECT_FALSE(s.ground.enabled);
    EXPECT_EQ(s.camera.position, Vec3(1, -5, 2));
    EXPECT_EQ(s.output, (dir / "out/x.####.exr").lexically_normal().string());
    EXPECT_NE(s.hash, load_scene(f.string()).hash);
}

TEST(SceneFile, FigureOutputKeys) {
    const fs::path dir = test::temp_dir();
    const fs::path f = write(dir, "a.toml", kScene);
    Scene s = load_scene(f.string(), {"render.film=transparent", "render.bit_depth=16",
                                      "render.dpi=300", "render.crop=[0.25, 0.75, 0, 0.5]",
                                      "render.view=\"ocio:AgX\"", "render.ocio_config=cfg.ocio"});
    EXPECT_EQ(s.render.film, FilmMode::Transparent);
    EXPECT_EQ(s.render.bit_depth, 16);
    EXPECT_EQ(s.render.dpi, 300.0);
    EXPECT_EQ(s.render.crop.x0, 0.25);
    EXPECT_EQ(s.render.crop.y1, 0.5);
    EXPECT_FALSE(s.render.crop.whole());
    EXPECT_EQ(s.render.ocio_view, "AgX");
    EXPECT_EQ(s.render.ocio_config, (dir / "cfg.ocio").lexically_normal().string());
    // The built-in curve's old name still loads, as the renamed curve.
    s = load_scene(f.string(), {"render.view=filmic"});
    EXPECT_EQ(s.render.view, image::ViewKind::AcesNarkowicz);
    EXPECT_TRUE(s.render.ocio_view.empty());
    EXPECT_TRUE(load_scene(f.string()).render.crop.whole());
    expect_error(f, {"render.crop", "x0 < x1"}, {"render.crop=[0.5, 0.5, 0, 1]"});
    expect_error(f, {"render.crop", "[x0, x1, y0, y1]"}, {"render.crop=[0, 1]"});
    expect_error(f, {"render.bit_depth", "8 or 16"}, {"render.bit_depth=12"});
    expect_error(f, {"render.film", "opaque, transparent"}, {"render.film=glass"});
    expect_error(f, {"render.view", "needs a view name"}, {"render.view=\"ocio:\""});
}

TEST(SceneFile, ShutterDefaultsTo180DegreesAndEntersTheHash) {
    const fs::path f = write(test::temp_dir(), "a.toml", kScene);
    const Scene s = load_scene(f.string());
    EXPECT_EQ(s.camera.shutter, 0.5);
    EXPECT_EQ(s.camera.shutter_curve, ShutterCurve::Box);
    const Scene t = load_scene(f.string(), {"camera.shutter=0", "camera.shutter_curve=triangle"});
    EXPECT_EQ(t.camera.shutter, 0.0);
    EXPECT_EQ(t.camera.shutter_curve, ShutterCurve::Triangle);
    // A blurred frame is not a sharp one: explicit and default 0.5 hash alike only via the key.
    EXPECT_NE(load_scene(f.string(), {"camera.shutter=0.25"}).hash, s.hash);
    expect_error(f, {"camera.shutter", "out of range"}, {"camera.shutter=1.5"});
    expect_error(f, {"shutter_curve", "box, triangle"}, {"camera.shutter_curve=cosine"});
}

TEST(SceneFile, BadDefinesAreErrors) {
    const fs::path f = write(test::temp_dir(), "a.toml", kScene);
    expect_error(f, {"-D render.spp", "key=value"}, {"render.spp"});
    expect_error(f, {"render.spp", "out of range"}, {"render.spp=0"});
    expect_error(f, {"unknown key 'render.sppp'"}, {"render.sppp=3"});
    expect_error(f, {"tree[0]", "no [[tree]]"}, {"tree[0].seed=3"});
    expect_error(f, {"camera.fov_deg", "expected a number"}, {"camera.fov_deg=wide"});
}

TEST(SceneFile, UnknownKeysAndBadValuesHaveFileAndLine) {
    const fs::path dir = test::temp_dir();
    expect_error(write(dir, "u.toml", "[camera]\nfov_deg = 30\nfovv = 3\n"),
                 {"u.toml:3:", "unknown key 'camera.fovv'"});
    expect_error(write(dir, "t.toml", "renderr = 1\n"), {"t.toml:1:", "unknown key 'renderr'"});
    expect_error(write(dir, "r.toml", "[render]\n\nspp = -1\n"),
                 {"r.toml:3:", "render.spp", "out of range"});
    expect_error(write(dir, "f.toml", "[render]\nframes = \"5-1\"\n"),
                 {"f.toml:2:", "render.frames"});
    expect_error(write(dir, "c.toml", "[camera]\nposition = [0, 0, 1]\nlook_at = [0, 0, 1]\n"),
                 {"c.toml:", "look_at"});
    expect_error(write(dir, "s.toml", "[sky]\ntype = \"hdri\"\n"), {"s.toml:2:", "gradient"});
    expect_error(write(dir, "e.toml", "[sky]\ntype = \"environment\"\nenvironment = \"no.exr\"\n"),
                 {"e.toml:3:", "file not found"});
    expect_error(write(dir, "g.toml", "[ground]\nmaterial = \"marble\"\n"),
                 {"g.toml:2:", "unknown material 'marble'"});
    expect_error(write(dir, "x.toml", "[render\n"), {"x.toml:1:", "TOML"});
    expect_error(dir / "missing.toml", {"missing.toml", "not found"});
}

TEST(SceneFile, MaterialsFromTheSceneDirectoryAndInline) {
    const fs::path dir = test::temp_dir();
    write(dir, "materials/ground.toml", "base_color = [0.5, 0.1, 0.1]\n");
    const fs::path f =
        write(dir, "scenes/a.toml",
              "[ground]\nmaterial = \"ground\"\n"
              "[[material]]\nname = \"shiny\"\nfrom = \"bark\"\nspecular_roughness = 0.1\n");
    const Scene s = load_scene(f.string());
    const int g = s.material_index("ground");
    ASSERT_GE(g, 0);
    EXPECT_EQ(s.materials[g].base_color,
              Vec3(0.5, 0.1, 0.1));  // ../materials beats the embedded one
    const int shiny = s.material_index("shiny");
    ASSERT_GE(shiny, 0);
    EXPECT_EQ(s.materials[shiny].specular_roughness, 0.1);
    EXPECT_GT(s.materials[shiny].specular_weight, 0.0);  // inherited from bark

    write(dir, "materials/bad.toml", "base_color = [2, 0, 0]\n");
    expect_error(write(dir, "scenes/b.toml", "[ground]\nmaterial = \"bad\"\n"),
                 {"bad.toml:1:", "base_color"});
    write(dir, "materials/typo.toml", "base_colour = [0.2, 0.2, 0.2]\n");
    expect_error(write(dir, "scenes/c.toml", "[ground]\nmaterial = \"typo\"\n"),
                 {"typo.toml:1:", "base_colour"});
}

TEST(SceneFile, UnrenderedOpenPbrParametersWarnWithFileAndLine) {
    const fs::path dir = test::temp_dir();
    write(dir, "materials/wax.toml", "base_color = [0.5, 0.5, 0.5]\nsubsurface_weight = 0.5\n");
    write(dir, "materials/glass.toml", "description = \"x\"\ntransmission_weight = 1\n");
    write(dir, "materials/veil.toml", "base_color = [1, 1, 1]\n\ngeometry_opacity = 0.5\n");
    write(dir, "materials/gauze.toml", "geometry_thin_walled = true\ngeometry_opacity = 0.5\n");
    write(dir, "materials/sheet.toml",
          "geometry_thin_walled = true\nsubsurface_weight = 1\ntransmission_weight = 0.5\n");
    auto warnings = [&](const std::string& material) {
        testing::internal::CaptureStderr();
        load_scene(write(dir, "scenes/use_" + material + ".toml",
                         "[ground]\nmaterial = \"" + material + "\"\n")
                       .string());
        return testing::internal::GetCapturedStderr();
    };
    const std::string wax = warnings("wax");
    EXPECT_NE(wax.find("warning: "), std::string::npos) << wax;
    EXPECT_NE(wax.find("wax.toml:2: subsurface_weight on a solid"), std::string::npos) << wax;
    EXPECT_NE(warnings("glass").find("glass.toml:2: transmission_weight on a solid"),
              std::string::npos);
    EXPECT_NE(warnings("veil").find("veil.toml:3: geometry_opacity < 1 is rendered on thin-walled"),
              std::string::npos);
    EXPECT_EQ(warnings("gauze"), "");  // leaves: stochastic opacity in the leaf filter
    EXPECT_EQ(warnings("sheet"), "");  // thin-walled subsurface and transmission are rendered
    // Inline materials: located in the scene file; `from` does not repeat the base's warning.
    testing::internal::CaptureStderr();
    load_scene(write(dir, "scenes/inline.toml",
                     "[ground]\nmaterial = \"w2\"\n[[material]]\nname = \"w2\"\nfrom = \"wax\"\n"
                     "[[material]]\nname = \"w3\"\nsubsurface_weight = 0.2\n")
                   .string());
    const std::string inl = testing::internal::GetCapturedStderr();
    EXPECT_NE(inl.find("wax.toml:2:"), std::string::npos) << inl;     // the library file, read once
    EXPECT_NE(inl.find("inline.toml:8:"), std::string::npos) << inl;  // w3's own key
    EXPECT_EQ(inl.find("inline.toml:5:"), std::string::npos) << inl;
}

TEST(SceneFile, EmbeddedMaterialsExist) {
    const auto names = embedded_material_names();
    for (const char* n : {"bark", "leaf", "ground"})
        EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
    MaterialLibrary lib({});
    const Material& leaf = lib.get("leaf", "x", 0);
    EXPECT_TRUE(leaf.geometry_thin_walled);
    EXPECT_GT(leaf.transmission_weight, 0.0);
}

TEST(SceneFile, RepositoryMaterialsAndFigure1Load) {
    for (const char* n : {"bark", "leaf", "ground"}) {
        const Material m = load_material_file(
            (test::source_dir() / "materials" / (std::string(n) + ".toml")).string());
        EXPECT_EQ(m.name, n);
    }
    const Material leaf = load_material_file((test::source_dir() / "materials/leaf.toml").string());
    EXPECT_TRUE(fs::exists(leaf.opacity_mask)) << leaf.opacity_mask;
}

}  // namespace
}  // namespace iamatree::scene
