// `iamatree study make|serve|analyze`: the perception study kit (docs/STUDY.md).
//   make STUDY.toml -o DIR [--no-render] [--threads N]: stimuli clips, manifest, orders, page
//   serve DIR [--port P] [--host H]: the rating page and the answer API until SIGINT/SIGTERM
//   analyze DIR -o REPORT_DIR [--no-plots]: Tables 2-3, paired tests, Figures 14-15
#include <iostream>
#include <memory>
#include <string>

#include "app/commands.h"
#include "app/version.h"
#include "core/error.h"
#include "core/log.h"
#include "study/analysis.h"
#include "study/answers.h"
#include "study/design.h"
#include "study/make_study.h"
#include "study/server.h"

namespace iamatree::app {

namespace {

struct StudyOptions {
    std::string study_file, dir, output, host = "127.0.0.1";
    int port = 8080, threads = 0;
    bool no_render = false, no_plots = false;
};

}  // namespace

void add_study_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<StudyOptions>();
    CLI::App* study = app.add_subcommand(
        "study", "Perception study: make stimuli and orders, serve the rating page, analyze");
    study->require_subcommand(1);

    CLI::App* make = study->add_subcommand(
        "make", "Render every stimulus clip and write the manifest, orders and rating page");
    make->add_option("study", o->study_file, "Study file (TOML), e.g. scenes/studies/paper.toml")
        ->required();
    make->add_option("-o,--output", o->output, "Study folder to write")->required();
    make->add_flag("--no-render", o->no_render,
                   "Write the design (manifest, orders, page) without the clips, for planning");
    make->add_option("-t,--threads", o->threads, "Threads for each render (0 = its default)")
        ->check(CLI::Range(0, 4096));
    make->callback([o, &exit_code] {
        study::MakeOptions m;
        m.study_file = o->study_file;
        m.out_dir = o->output;
        m.no_render = o->no_render;
        m.threads = o->threads;
        m.version = kVersion;
        const study::MakeSummary s = study::make_study(m);
        std::cout << "{\"stimuli\": " << s.stimuli << ", \"rendered\": " << s.rendered
                  << ", \"reused\": " << s.reused << ", \"orders\": \"" << s.order_design
                  << "\", \"clips\": " << (o->no_render ? "false" : "true") << "}\n";
        exit_code = 0;
    });

    CLI::App* serve = study->add_subcommand(
        "serve", "Serve a study folder's rating page and store the answers (Ctrl-C stops)");
    serve->add_option("dir", o->dir, "Study folder made by 'study make'")->required();
    serve->add_option("--port", o->port, "TCP port (0 = any free port)")
        ->check(CLI::Range(0, 65535));
    serve->add_option("--host", o->host,
                      "Address to listen on (default 127.0.0.1: this machine only)");
    serve->callback([o, &exit_code] {
        study::ServeOptions s;
        s.dir = o->dir;
        s.host = o->host;
        s.port = o->port;
        if (s.host != "127.0.0.1" && s.host != "::1" && s.host != "localhost")
            warn("study serve: listening on " + s.host +
                 ", not loopback: anyone who can reach it can post answers");
        study::serve_until_signal(s);
        exit_code = 0;
    });

    CLI::App* analyze = study->add_subcommand(
        "analyze", "Confusion matrix, mean ratings with 95% CI, Wilcoxon tests, charts");
    analyze->add_option("dir", o->dir, "Study folder with answers.jsonl")->required();
    analyze->add_option("-o,--output", o->output, "Report folder")->required();
    analyze->add_flag("--no-plots", o->no_plots, "Skip the gnuplot charts");
    analyze->callback([o, &exit_code] {
        const study::Design d = study::load_design(o->dir);
        const study::AnswerFile answers =
            study::read_answers(std::string(o->dir) + "/answers.jsonl");
        for (const std::string& p : answers.problems) warn("study analyze: " + p);
        const study::StudyAnalysis a = study::analyze_answers(d, answers);
        study::write_report(d, a, o->output, !o->no_plots);
        std::cout << "{\"answers\": " << a.answers << ", \"participants\": " << a.participants
                  << ", \"problems\": " << a.problems.size() << ", \"report\": \"" << o->output
                  << "/report.md\"}\n";
        exit_code = 0;
    });
}

}  // namespace iamatree::app
