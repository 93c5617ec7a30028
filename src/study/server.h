#pragma once
// `iamatree study serve`: the rating page, the blinded study view and the clips of one study
// folder over HTTP (cpp-httplib), and the answer API. Only an allow-list of files inside DIR is
// served (the page, study.json, the manifest's clips); manifest.json, orders.json and
// answers.jsonl are never served, so a participant cannot read which clip shows which emotion.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

namespace iamatree::study {

struct ServeOptions {
    std::filesystem::path dir;
    std::string host = "127.0.0.1";
    int port = 8080;  // 0 = any free port
};

class StudyServer {
public:
    explicit StudyServer(const ServeOptions& options);  // loads the design; input errors throw
    ~StudyServer();
    // Binds; returns the port (the chosen one when options.port == 0). Throws when it cannot.
    int bind();
    // Serves until stop() (from any thread or a signal-watching thread).
    void run();
    void stop();

private:
    struct Impl;
    std::unique_ptr<Impl> m;
};

// Blocks SIGINT/SIGTERM in this thread (call before starting others), binds, prints the URL,
// serves, and returns when one of them arrives.
void serve_until_signal(const ServeOptions& options);

}  // namespace iamatree::study
