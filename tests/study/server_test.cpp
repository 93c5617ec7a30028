// The answer server in-process on a free loopback port, driven by cpp-httplib's client: bad
// input (400, nothing stored), the allow-list (no traversal, no symlink out, no private files),
// Range requests for video, resuming, duplicates, and many concurrent posts.
#include "study/server.h"

#include <gtest/gtest.h>
#include <httplib.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/atomic_file.h"
#include "study/answers.h"
#include "study/design.h"
#include "study/study_fixture.h"

namespace iamatree::study {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

class ServerTest : public ::testing::Test {
protected:
    void start(int participants) {
        dir = test::make_study_dir(test::study_toml(participants, test::kPathOnly));
        design = load_design(dir);
        for (const Stimulus& s : design.stimuli)
            std::ofstream(dir / s.file, std::ios::binary) << std::string(100000, 'v') << s.id;
        ServeOptions o;
        o.dir = dir;
        o.port = 0;
        server = std::make_unique<StudyServer>(o);
        port = server->bind();
        thread = std::thread([this] { server->run(); });
    }
    void TearDown() override {
        if (server) server->stop();
        if (thread.joinable()) thread.join();
    }
    httplib::Client client() { return httplib::Client("127.0.0.1", port); }
    json answer(const std::string& p, int trial, int valence = 5) {
        return {
            {"participant", p}, {"stimulus", design.orders.at(p)[static_cast<std::size_t>(trial)]},
            {"trial", trial},   {"valence", valence},
            {"arousal", 3},     {"adjective", "Very Happy"},
            {"rt_ms", 1234.5}};
    }
    int post(const json& body, std::string* reply = nullptr) {
        auto c = client();
        auto r = c.Post("/api/answer", body.dump(), "application/json");
        if (!r) return -1;
        if (reply) *reply = r->body;
        return r->status;
    }
    std::string stored() {
        return fs::exists(dir / "answers.jsonl") ? read_file(dir / "answers.jsonl") : "";
    }

    fs::path dir;
    Design design;
    std::unique_ptr<StudyServer> server;
    std::thread thread;
    int port = 0;
};

TEST_F(ServerTest, ValidAnswerIsStoredAsOneLine) {
    start(2);
    std::string reply;
    EXPECT_EQ(post(answer("P01", 0), &reply), 200);
    EXPECT_EQ(json::parse(reply)["stored"], true);
    const AnswerFile f = read_answers(dir / "answers.jsonl");
    ASSERT_EQ(f.answers.size(), 1u);
    EXPECT_TRUE(f.problems.empty());
    EXPECT_EQ(f.answers[0]["valence"], 5);
    EXPECT_EQ(f.answers[0]["adjective"], "Very Happy");
    EXPECT_EQ(f.answers[0]["stimulus"], design.orders.at("P01")[0]);
}

TEST_F(ServerTest, BadAnswersAre400AndNothingIsStored) {
    start(2);
    std::vector<json> bad;
    auto with = [&](const std::string& key, const json& value) {
        json a = answer("P01", 0);
        a[key] = value;
        return a;
    };
    bad.push_back(with("participant", "P99"));
    bad.push_back(with("stimulus", "s99"));
    bad.push_back(with("stimulus", design.orders.at("P01")[1]));  // not trial 0's stimulus
    bad.push_back(with("trial", 6));
    bad.push_back(with("trial", -1));
    bad.push_back(with("valence", 0));
    bad.push_back(with("valence", 8));
    bad.push_back(with("valence", 4.5));
    bad.push_back(with("valence", "4"));
    bad.push_back(with("arousal", nullptr));
    bad.push_back(with("adjective", "Angry"));
    bad.push_back(with("rt_ms", -3));
    bad.push_back(with("colour", "red"));  // unknown item
    json missing = answer("P01", 0);
    missing.erase("arousal");
    bad.push_back(missing);
    bad.push_back(json::array({1, 2}));
    for (const json& b : bad) {
        std::string reply;
        EXPECT_EQ(post(b, &reply), 400) << b.dump();
        EXPECT_TRUE(json::parse(reply).contains("error")) << reply;
    }
    auto c = client();
    auto r = c.Post("/api/answer", "{not json", "application/json");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 400);
    EXPECT_EQ(stored(), "");
}

TEST_F(ServerTest, DuplicatesKeepTheFirstAndProgressResumes) {
    start(2);
    EXPECT_EQ(post(answer("P01", 0, 2)), 200);
    std::string reply;
    EXPECT_EQ(post(answer("P01", 0, 6), &reply), 200);
    EXPECT_EQ(json::parse(reply)["duplicate"], true);
    EXPECT_EQ(post(answer("P01", 1)), 200);
    const AnswerFile f = read_answers(dir / "answers.jsonl");
    ASSERT_EQ(f.answers.size(), 2u);
    EXPECT_EQ(f.answers[0]["valence"], 2);
    auto c = client();
    auto r = c.Get("/api/progress?participant=P01");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200);
    const json p = json::parse(r->body);
    EXPECT_EQ(p["next_trial"], 2);
    EXPECT_EQ(p["total"], 6);
    EXPECT_EQ(p["order"].get<std::vector<std::string>>(), design.orders.at("P01"));
    r = c.Get("/api/progress?participant=P02");
    EXPECT_EQ(json::parse(r->body)["next_trial"], 0);
    r = c.Get("/api/progress?participant=nobody");
    EXPECT_EQ(r->status, 400);
}

TEST_F(ServerTest, ServesOnlyTheAllowListInsideDir) {
    start(1);
    fs::create_directories(dir / "../outside");
    std::ofstream(dir / "../outside/secret.txt") << "TOP-SECRET-CONTENT";
    // A clip replaced by a symlink that leaves DIR must not be followed.
    const Stimulus& s2 = design.stimuli[1];
    fs::remove(dir / s2.file);
    fs::create_symlink(dir / "../outside/secret.txt", dir / s2.file);
    auto c = client();
    for (const char* path : {"/index.html", "/study.js", "/study.css", "/study.json", "/"}) {
        auto r = c.Get(path);
        ASSERT_TRUE(r) << path;
        EXPECT_EQ(r->status, 200) << path;
    }
    EXPECT_NE(c.Get("/index.html")->get_header_value("Content-Type").find("text/html"),
              std::string::npos);
    for (const char* path :
         {"/manifest.json", "/orders.json", "/answers.jsonl", "/../outside/secret.txt",
          "/clips/../../outside/secret.txt", "/%2e%2e/outside/secret.txt",
          "/clips/%2e%2e/manifest.json", "/etc/passwd", "//etc/passwd", "/study.toml"}) {
        auto r = c.Get(path);
        ASSERT_TRUE(r) << path;
        EXPECT_NE(r->status, 200) << path;
        EXPECT_EQ(r->body.find("TOP-SECRET"), std::string::npos) << path;
    }
    auto sym = c.Get("/" + s2.file);
    ASSERT_TRUE(sym);
    EXPECT_EQ(sym->status, 404);
}

TEST_F(ServerTest, VideoSupportsRangeRequests) {
    start(1);
    const Stimulus& s = design.stimuli[0];
    const std::string whole = read_file(dir / s.file);
    auto c = client();
    auto full = c.Get("/" + s.file);
    ASSERT_TRUE(full);
    EXPECT_EQ(full->status, 200);
    EXPECT_EQ(full->body, whole);
    EXPECT_EQ(full->get_header_value("Content-Type"), "video/mp4");
    EXPECT_EQ(full->get_header_value("Accept-Ranges"), "bytes");
    auto part = c.Get("/" + s.file, {{"Range", "bytes=99990-100001"}});
    ASSERT_TRUE(part) << httplib::to_string(part.error());
    EXPECT_EQ(part->status, 206);
    EXPECT_EQ(part->body, whole.substr(99990, 12));
    EXPECT_NE(part->get_header_value("Content-Range").find("bytes 99990-100001/100003"),
              std::string::npos);
    // Past the end: the end is clamped; a start past the end is 416.
    auto tail = c.Get("/" + s.file, {{"Range", "bytes=99990-200000"}});
    ASSERT_TRUE(tail) << httplib::to_string(tail.error());
    EXPECT_EQ(tail->status, 206);
    EXPECT_EQ(tail->body, whole.substr(99990));
    auto beyond = c.Get("/" + s.file, {{"Range", "bytes=200000-"}});
    ASSERT_TRUE(beyond);
    EXPECT_EQ(beyond->status, 416);
    auto open_end = c.Get("/" + s.file, {{"Range", "bytes=100000-"}});
    ASSERT_TRUE(open_end);
    EXPECT_EQ(open_end->status, 206);
    EXPECT_EQ(open_end->body, whole.substr(100000));
}

TEST_F(ServerTest, ConcurrentPostsAreEveryOneWholeAndPresent) {
    start(24);  // 24 participants x 6 stimuli = 144 answers from 12 threads at once
    std::vector<std::thread> threads;
    std::atomic<int> ok{0};
    for (int t = 0; t < 12; ++t)
        threads.emplace_back([&, t] {
            for (int p = t; p < 24; p += 12)
                for (int trial = 0; trial < 6; ++trial) {
                    char id[16];
                    std::snprintf(id, sizeof id, "P%02d", p + 1);
                    if (post(answer(id, trial, 1 + (p + trial) % 7)) == 200) ++ok;
                }
        });
    for (auto& th : threads) th.join();
    EXPECT_EQ(ok.load(), 144);
    const std::string text = stored();
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\n');
    const AnswerFile f = read_answers(dir / "answers.jsonl");
    EXPECT_TRUE(f.problems.empty());
    EXPECT_EQ(f.duplicates, 0);
    ASSERT_EQ(f.answers.size(), 144u);
    std::set<std::pair<std::string, std::string>> keys;
    for (const json& a : f.answers)
        keys.emplace(a["participant"].get<std::string>(), a["stimulus"].get<std::string>());
    EXPECT_EQ(keys.size(), 144u);
}

TEST(AnswerLog, TwoLogsOnOneFileAndATornTail) {
    // Two AnswerLog objects stand for two server processes: each sees the other's lines (no
    // duplicate slips through) and the flock keeps lines whole.
    const fs::path file = iamatree::test::temp_dir() / "answers.jsonl";
    std::ofstream(file) << "{\"participant\":\"P01\",\"stimulus\":\"s01\"}\n"
                        << "{\"participant\":\"P01\",\"stimulus\":\"s0";  // killed mid-line
    AnswerLog a(file), b(file);
    Answer x;
    x.participant = "P01";
    x.stimulus = "s02";
    x.likert = {{"valence", 3}, {"arousal", 4}};
    x.adjective = "Calm";
    EXPECT_EQ(a.append(x), AnswerLog::Result::Stored);
    EXPECT_EQ(b.append(x), AnswerLog::Result::Duplicate);
    x.stimulus = "s01";
    EXPECT_EQ(b.append(x), AnswerLog::Result::Duplicate);  // the pre-existing complete line
    x.stimulus = "s03";
    EXPECT_EQ(b.append(x), AnswerLog::Result::Stored);
    EXPECT_EQ(a.answered("P01"), (std::set<std::string>{"s01", "s02", "s03"}));
    const AnswerFile f = read_answers(file);
    EXPECT_TRUE(f.problems.empty());  // the torn tail was cut before the first append
    EXPECT_EQ(f.answers.size(), 3u);
}

TEST(AnswerFileReader, FlagsAnUnterminatedLastLineAndGarbage) {
    const fs::path file = iamatree::test::temp_dir() / "answers.jsonl";
    std::ofstream(file) << "{\"participant\":\"P01\",\"stimulus\":\"s01\"}\n"
                        << "garbage\n"
                        << "{\"participant\":\"P01\",\"stimulus\":\"s01\"}\n"
                        << "{\"participant\":\"P01\",\"stim";
    const AnswerFile f = read_answers(file);
    EXPECT_EQ(f.answers.size(), 1u);
    EXPECT_EQ(f.duplicates, 1);
    ASSERT_EQ(f.problems.size(), 2u);
    EXPECT_NE(f.problems[0].find("answers.jsonl:2"), std::string::npos);
    EXPECT_NE(f.problems[1].find("unterminated"), std::string::npos);
}

}  // namespace
}  // namespace iamatree::study
