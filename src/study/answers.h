#pragma once
// Participants' answers: validation of a posted answer against the design, and the durable
// append-only log DIR/answers.jsonl (one JSON object per line). docs/STUDY.md "answers.jsonl".
#include <filesystem>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "study/design.h"

namespace iamatree::study {

struct Answer {
    std::string participant, stimulus;
    int trial = 0;  // 0-based position of the stimulus in the participant's order
    std::map<std::string, int> likert;  // "valence" -> 1..7, "arousal" -> 1..7
    std::string adjective;
    double rt_ms = 0.0;  // from the end of the first viewing to the answer
};

// A posted answer, checked against the design: unknown or missing keys, an unknown participant
// or stimulus, a trial that is not the stimulus' place in the order, values out of range or not
// integers, an adjective not in the list. Returns the error message, or nullopt when valid.
std::optional<std::string> validate_answer(const Design& d, const nlohmann::json& posted,
                                           Answer& out);

nlohmann::json answer_json(const Answer& a);

// Appends answers to DIR/answers.jsonl so that concurrent participants, two server processes on
// one folder and a crash at any moment lose nothing acknowledged and leave no torn line: each
// append takes a process mutex and an exclusive flock, cuts off an unterminated tail a crashed
// writer left (never acknowledged), reads lines other processes appended, writes the whole line
// with one write(2) on an O_APPEND descriptor and fsyncs before returning.
// Duplicates of (participant, stimulus) keep the FIRST answer; later ones are not written.
class AnswerLog {
public:
    explicit AnswerLog(std::filesystem::path file);
    ~AnswerLog();
    AnswerLog(const AnswerLog&) = delete;
    AnswerLog& operator=(const AnswerLog&) = delete;

    enum class Result { Stored, Duplicate };
    Result append(const Answer& a);  // throws Error on an I/O failure (nothing acknowledged)
    // Stimuli the participant has answered (from every process's appends).
    std::set<std::string> answered(const std::string& participant);

private:
    void catch_up_locked();  // reads new complete lines since m_scanned
    std::filesystem::path m_file;
    int m_fd = -1;
    std::mutex m_mutex;
    long long m_scanned = 0;
    std::set<std::pair<std::string, std::string>> m_seen;
};

// Reading the log for analysis. Lines that do not parse or do not end with '\n' (a writer killed
// mid-line) are skipped and reported; the first answer of each (participant, stimulus) counts.
struct AnswerFile {
    std::vector<nlohmann::json> answers;
    std::vector<std::string> problems;  // "answers.jsonl:12: ..."
    int duplicates = 0;
};
AnswerFile read_answers(const std::filesystem::path& file);

}  // namespace iamatree::study
