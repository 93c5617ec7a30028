#include "study/server.h"

#include <httplib.h>
#include <signal.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <map>
#include <thread>

#include "core/error.h"
#include "core/log.h"
#include "study/answers.h"
#include "study/design.h"

namespace iamatree::study {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string content_type_of(const fs::path& p) {
    const std::string ext = p.extension().string();
    if (ext == ".html") return "text/html; charset=utf-8";
    if (ext == ".js") return "text/javascript; charset=utf-8";
    if (ext == ".css") return "text/css; charset=utf-8";
    if (ext == ".json") return "application/json";
    if (ext == ".mp4") return "video/mp4";
    return "application/octet-stream";
}

void json_reply(httplib::Response& res, int status, const json& body) {
    res.status = status;
    res.set_content(body.dump() + "\n", "application/json");
}

void error_reply(httplib::Response& res, int status, const std::string& message) {
    json_reply(res, status, {{"error", message}});
}

// cpp-httplib 0.11.4 neither clamps a range that ends past the end of the file (it then sends
// a Content-Length it cannot fill and the client sees a broken reply) nor refuses one that
// starts past it (it answers a negative length). RFC 9110 14.1.2: clamp the end, refuse (416)
// a range that starts at or past the end. The server's Request object is not const (it is the
// one httplib parsed into and applies the ranges from); the handler API merely passes it so.
bool clamp_ranges(httplib::Request& req, std::size_t size) {
    const auto n = static_cast<ssize_t>(size);
    for (auto& [first, last] : req.ranges) {
        if (first == -1) continue;  // suffix "bytes=-N": httplib handles it
        if (first >= n || (last != -1 && last < first)) return false;
        if (last == -1 || last >= n) last = n - 1;
    }
    return true;
}

}  // namespace

struct StudyServer::Impl {
    ServeOptions options;
    fs::path root;  // canonical DIR
    Design design;
    AnswerLog log;
    std::map<std::string, fs::path> files;  // URL path -> file inside root
    httplib::Server http;
    int port = 0;

    explicit Impl(const ServeOptions& o)
        : options(o),
          root(fs::canonical(o.dir)),
          design(load_design(root)),
          log(root / "answers.jsonl") {
        for (const char* name : {"index.html", "study.js", "study.css", "study.json"})
            files[std::string("/") + name] = root / name;
        int missing = 0;
        for (const Stimulus& s : design.stimuli) {
            files["/" + s.file] = root / s.file;
            missing += fs::is_regular_file(root / s.file) ? 0 : 1;
        }
        if (missing)
            warn("study serve: " + std::to_string(missing) + " of " +
                 std::to_string(design.stimuli.size()) + " clips are missing from " +
                 (root / "clips").string() +
                 (design.clips_rendered ? "" : " (the study was made with --no-render)"));
        routes();
    }

    // The file for a URL path, or empty: only allow-listed names, and only when the file's real
    // location (symlinks resolved) is still inside DIR.
    fs::path resolve(const std::string& url_path) const {
        const auto it = files.find(url_path == "/" ? "/index.html" : url_path);
        if (it == files.end()) return {};
        std::error_code ec;
        const fs::path real = fs::canonical(it->second, ec);
        if (ec || !fs::is_regular_file(real)) return {};
        const auto rel = real.lexically_relative(root);
        if (rel.empty() || *rel.begin() == "..") return {};
        return real;
    }

    void serve_file(const httplib::Request& req, httplib::Response& res) {
        const fs::path file = resolve(req.path);
        if (file.empty()) return error_reply(res, 404, "not found: " + req.path);
        std::error_code ec;
        const auto size = static_cast<std::size_t>(fs::file_size(file, ec));
        auto in = std::make_shared<std::ifstream>(file, std::ios::binary);
        if (ec || !*in) return error_reply(res, 404, "not found: " + req.path);
        if (!clamp_ranges(const_cast<httplib::Request&>(req), size)) {
            res.set_header("Content-Range", "bytes */" + std::to_string(size));
            return error_reply(res, 416, "range not satisfiable");
        }
        res.set_header("Accept-Ranges", "bytes");
        res.set_header("Cache-Control", "no-store");
        // A sized provider: cpp-httplib answers Range requests (206) from it, as <video> needs.
        res.set_content_provider(
            size, content_type_of(file),
            [in](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
                std::vector<char> buf(std::min<std::size_t>(length, 1 << 16));
                in->clear();
                in->seekg(static_cast<std::streamoff>(offset));
                in->read(buf.data(), static_cast<std::streamsize>(buf.size()));
                const auto got = static_cast<std::size_t>(in->gcount());
                if (got == 0) return false;
                return sink.write(buf.data(), got);
            });
    }

    json progress(const std::string& participant) {
        const auto& order = design.orders.at(participant);
        const std::set<std::string> done = log.answered(participant);
        int next = 0;
        while (next < static_cast<int>(order.size()) &&
               done.count(order[static_cast<std::size_t>(next)]))
            ++next;
        return {{"participant", participant},
                {"order", order},
                {"answered", std::vector<std::string>(done.begin(), done.end())},
                {"next_trial", next},
                {"total", order.size()}};
    }

    void routes() {
        http.Get("/api/progress", [this](const httplib::Request& req, httplib::Response& res) {
            const std::string p = req.get_param_value("participant");
            if (!design.has_participant(p))
                return error_reply(res, 400, "unknown participant '" + p + "'");
            try {
                json_reply(res, 200, progress(p));
            } catch (const std::exception& e) {
                error_reply(res, 500, e.what());
            }
        });
        http.Post("/api/answer", [this](const httplib::Request& req, httplib::Response& res) {
            const json posted = json::parse(req.body, nullptr, false);
            if (posted.is_discarded()) return error_reply(res, 400, "the body is not JSON");
            Answer a;
            if (auto problem = validate_answer(design, posted, a))
                return error_reply(res, 400, *problem);
            try {
                const bool stored = log.append(a) == AnswerLog::Result::Stored;
                json_reply(res, 200, {{"stored", stored}, {"duplicate", !stored}});
            } catch (const std::exception& e) {
                warn(std::string("study serve: ") + e.what());
                error_reply(res, 500, "the answer could not be stored");
            }
        });
        http.Get(R"(/.*)", [this](const httplib::Request& req, httplib::Response& res) {
            serve_file(req, res);
        });
        http.set_payload_max_length(64 * 1024);  // an answer is a few hundred bytes
    }
};

StudyServer::StudyServer(const ServeOptions& options) {
    if (!fs::is_directory(options.dir))
        throw_input_error(options.dir.string(), 0, "not a study folder");
    m = std::make_unique<Impl>(options);
}

StudyServer::~StudyServer() = default;

int StudyServer::bind() {
    if (m->options.port == 0)
        m->port = m->http.bind_to_any_port(m->options.host.c_str());
    else
        m->port =
            m->http.bind_to_port(m->options.host.c_str(), m->options.port) ? m->options.port : -1;
    if (m->port < 0)
        throw_input_error("", 0,
                          "cannot listen on " + m->options.host + ":" +
                              std::to_string(m->options.port) +
                              " (in use, or not an address "
                              "of this machine)");
    return m->port;
}

void StudyServer::run() { m->http.listen_after_bind(); }
void StudyServer::stop() { m->http.stop(); }

void serve_until_signal(const ServeOptions& options) {
    sigset_t signals;
    sigemptyset(&signals);
    sigaddset(&signals, SIGINT);
    sigaddset(&signals, SIGTERM);
    // Blocked here, so every thread started below inherits the mask and only sigwait sees them.
    pthread_sigmask(SIG_BLOCK, &signals, nullptr);
    StudyServer server(options);
    const int port = server.bind();
    const std::string host =
        options.host.find(':') != std::string::npos ? "[" + options.host + "]" : options.host;
    std::printf(
        "iamatree study: serving %s on http://%s:%d/index.html?participant=P01\n"
        "(Ctrl-C stops; answers go to %s)\n",
        options.dir.string().c_str(), host.c_str(), port,
        (options.dir / "answers.jsonl").string().c_str());
    std::fflush(stdout);
    std::atomic<bool> signalled{false};
    std::thread watcher([&] {
        int sig = 0;
        sigwait(&signals, &sig);
        signalled = true;
        server.stop();
    });
    server.run();
    // run() also returns if listening fails; wake the watcher so it can be joined.
    if (!signalled) pthread_kill(watcher.native_handle(), SIGTERM);
    watcher.join();
    inform("study serve: stopped");
}

}  // namespace iamatree::study
