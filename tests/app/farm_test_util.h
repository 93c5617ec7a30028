#pragma once
// Helpers of the farm and clip CLI tests: a tiny renderable scene, a shell command's output,
// an environment variable set for one scope.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

namespace iamatree::test {

// Ground and sky only, so frames render in milliseconds without motion files.
inline std::filesystem::path write_sky_scene(const std::filesystem::path& dir, int width = 32,
                                             int height = 24, int spp = 2) {
    std::filesystem::create_directories(dir);
    const std::filesystem::path p = dir / "sky.toml";
    std::ofstream(p) << "[camera]\nposition = [0, -3, 1]\nlook_at = [0, 0, 0.5]\nfov_deg = 40\n"
                        "[sun]\nelevation_deg = 45\nirradiance = 3\n[render]\nwidth = "
                     << width << "\nheight = " << height << "\nspp = " << spp << "\nfps = 12\n";
    return p;
}

// stdout of `command` run by /bin/sh (tests only: inspecting outputs with ffprobe and friends).
inline std::string shell_output(const std::string& command) {
    std::string out;
    if (FILE* p = ::popen(command.c_str(), "r")) {
        char buf[4096];
        std::size_t n;
        while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
        ::pclose(p);
    }
    return out;
}

class ScopedEnv {
public:
    ScopedEnv(const char* name, const std::optional<std::string>& value) : m_name(name) {
        if (const char* old = std::getenv(name)) m_old = old;
        if (value)
            ::setenv(name, value->c_str(), 1);
        else
            ::unsetenv(name);
    }
    ~ScopedEnv() {
        if (m_old)
            ::setenv(m_name, m_old->c_str(), 1);
        else
            ::unsetenv(m_name);
    }

private:
    const char* m_name;
    std::optional<std::string> m_old;
};

}  // namespace iamatree::test
