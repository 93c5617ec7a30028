#include "support/test_support.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

namespace iamatree::test {
namespace fs = std::filesystem;

std::optional<fs::path> shared_dir() {
    const char* env = std::getenv("IAT_SHARED_DIR");
    if (!env) env = IAT_DEFAULT_SHARED_DIR;  // the environment overrides the configured path
    if (!*env) return std::nullopt;
    fs::path p(env);
    std::error_code ec;
    if (!fs::is_directory(p, ec)) return std::nullopt;
    return fs::canonical(p, ec);
}

fs::path source_dir() {
    const char* env = std::getenv("IAT_SOURCE_DIR");
    return fs::path(env ? env : IAT_DEFAULT_SOURCE_DIR);
}

std::filesystem::path write_text(const std::filesystem::path& path, const std::string& text) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path;
}

fs::path temp_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "test";
    for (char& c : name)
        if (c == '/') c = '_';
    fs::path p = fs::path(IAT_TEST_TMP_ROOT) / (name + "." + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

std::string cli_binary() {
    const char* bin = std::getenv("IAT_BINARY");
    return bin ? bin : IAT_DEFAULT_BINARY;
}

CliResult run_cli(const std::vector<std::string>& args, double timeout_s) {
    CliResult r;
    const std::string binary = cli_binary();
    const char* bin = binary.c_str();
    // Own scratch directory per call: must not reuse temp_dir(), which empties the test's
    // directory (and so would delete the inputs a test prepared there).
    static int call = 0;
    fs::path dir = fs::path(IAT_TEST_TMP_ROOT) /
                   ("cli." + std::to_string(::getpid()) + "." + std::to_string(call++));
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::path out = dir / "stdout", err = dir / "stderr";
    pid_t pid = fork();
    if (pid == 0) {
        int in = open("/dev/null", O_RDONLY);
        int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(in, 0);
        dup2(o, 1);
        dup2(e, 2);
        std::vector<char*> argv;
        argv.push_back(const_cast<char*>(bin));
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(bin, argv.data());
        _exit(127);
    }
    int status = 0;
    if (timeout_s > 0) {
        const auto deadline =
            std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
        while (waitpid(pid, &status, WNOHANG) == 0) {
            if (std::chrono::steady_clock::now() > deadline) {
                kill(pid, SIGKILL);
                r.timed_out = true;
                waitpid(pid, &status, 0);
                break;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
    } else {
        waitpid(pid, &status, 0);
    }
    if (WIFEXITED(status))
        r.exit_code = WEXITSTATUS(status);
    else if (WIFSIGNALED(status))
        r.signal = WTERMSIG(status);
    auto slurp = [](const fs::path& p) {
        std::ifstream in(p, std::ios::binary);
        std::stringstream ss;
        ss << in.rdbuf();
        return ss.str();
    };
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
}

std::string ground_sky_scene(int width, int height, int spp) {
    return "[camera]\nposition = [0, -3, 1]\nlook_at = [0, 0, 0.5]\nfov_deg = 40\n"
           "[sun]\nelevation_deg = 45\nirradiance = 3\n[render]\nwidth = " +
           std::to_string(width) + "\nheight = " + std::to_string(height) +
           "\nspp = " + std::to_string(spp) + "\n";
}

}  // namespace iamatree::test
