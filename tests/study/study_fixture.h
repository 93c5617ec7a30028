#pragma once
// A small study folder for the study tests: 2 emotions x 3 chunks x 1 condition (6 stimuli) or
// as asked, made by the real `make_study(--no-render)` from a study file whose motion and scene
// files are placeholders (with --no-render they are only hashed, never rendered).
#include <filesystem>
#include <fstream>
#include <string>

#include "study/make_study.h"
#include "support/test_support.h"

namespace iamatree::study::test {

inline std::string study_toml(int participants, const std::string& conditions,
                              const std::string& extra = "") {
    std::string s =
        "title = \"test study\"\nseed = 7\nparticipants = " + std::to_string(participants) + "\n" +
        extra +
        "\n[render]\nscene = \"base.toml\"\nfps = 10\n"
        "[[motion]]\nemotion = \"happy\"\nmotion = \"happy.bvh\"\n"
        "[[motion]]\nemotion = \"sad\"\nmotion = \"sad.bvh\"\n"
        "[[chunk]]\nname = \"a\"\nstart_s = 0\nend_s = 1\n"
        "[[chunk]]\nname = \"b\"\nstart_s = 1\nend_s = 2\n"
        "[[chunk]]\nname = \"c\"\nstart_s = 2\nend_s = 3\n";
    s += conditions;
    return s;
}

inline const char* kPathOnly = "[[condition]]\nname = \"path\"\n";
inline const char* kRasterAndPath =
    "[[condition]]\nname = \"raster\"\n[[condition]]\nname = \"path\"\n";

// Writes the study file and its placeholder inputs into `dir`, returns the study file.
inline std::filesystem::path write_study(const std::filesystem::path& dir,
                                         const std::string& toml) {
    for (const char* f : {"base.toml", "happy.bvh", "sad.bvh"}) std::ofstream(dir / f) << f;
    const auto file = dir / "study.toml";
    std::ofstream(file) << toml;
    return file;
}

// A study folder (manifest, orders, study.json, page) without clips.
inline std::filesystem::path make_study_dir(const std::string& toml) {
    const auto dir = iamatree::test::temp_dir();
    MakeOptions o;
    o.study_file = write_study(dir, toml);
    o.out_dir = dir / "study";
    o.no_render = true;
    o.version = "test";
    make_study(o);
    return o.out_dir;
}

}  // namespace iamatree::study::test
