#include "study/answers.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/input_file.h"

namespace iamatree::study {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::optional<int> integer_in(const json& v, int lo, int hi) {
    if (!v.is_number_integer() && !v.is_number_unsigned()) return std::nullopt;
    const auto x = v.get<long long>();
    if (x < lo || x > hi) return std::nullopt;
    return static_cast<int>(x);
}

}  // namespace

std::optional<std::string> validate_answer(const Design& d, const json& posted, Answer& out) {
    if (!posted.is_object()) return "the answer must be a JSON object";
    std::set<std::string> known = {"participant", "stimulus", "trial", "adjective", "rt_ms"};
    for (const LikertItem& item : d.likert) known.insert(item.id);
    for (const auto& [key, value] : posted.items())
        if (!known.count(key)) return "unknown item '" + key + "'";
    for (const std::string& key : known)
        if (!posted.contains(key)) return "missing item '" + key + "'";

    if (!posted["participant"].is_string()) return "participant must be a string";
    out.participant = posted["participant"];
    const auto order = d.orders.find(out.participant);
    if (order == d.orders.end()) return "unknown participant '" + out.participant + "'";
    if (!posted["stimulus"].is_string()) return "stimulus must be a string";
    out.stimulus = posted["stimulus"];
    if (!d.find_stimulus(out.stimulus)) return "unknown stimulus '" + out.stimulus + "'";
    const int n = static_cast<int>(order->second.size());
    const auto trial = integer_in(posted["trial"], 0, n - 1);
    if (!trial) return "trial must be an integer in [0, " + std::to_string(n - 1) + "]";
    if (order->second[static_cast<std::size_t>(*trial)] != out.stimulus)
        return "stimulus '" + out.stimulus + "' is not trial " + std::to_string(*trial) +
               " of participant " + out.participant;
    out.trial = *trial;
    out.likert.clear();
    for (const LikertItem& item : d.likert) {
        const auto v = integer_in(posted[item.id], item.min, item.max);
        if (!v)
            return item.id + " must be an integer in [" + std::to_string(item.min) + ", " +
                   std::to_string(item.max) + "]";
        out.likert[item.id] = *v;
    }
    if (!posted["adjective"].is_string()) return "adjective must be a string";
    out.adjective = posted["adjective"];
    bool listed = false;
    for (const std::string& a : d.adjectives) listed = listed || a == out.adjective;
    if (!listed) return "unknown adjective '" + out.adjective + "'";
    const json& rt = posted["rt_ms"];
    if (!rt.is_number() || !std::isfinite(rt.get<double>()) || rt.get<double>() < 0 ||
        rt.get<double>() > 864e5)
        return "rt_ms must be a number of milliseconds in [0, 86400000]";
    out.rt_ms = rt.get<double>();
    return std::nullopt;
}

json answer_json(const Answer& a) {
    json j = {{"participant", a.participant},
              {"stimulus", a.stimulus},
              {"trial", a.trial},
              {"adjective", a.adjective},
              {"rt_ms", a.rt_ms}};
    for (const auto& [k, v] : a.likert) j[k] = v;
    return j;
}

namespace {

[[noreturn]] void io_error(const fs::path& file, const std::string& what) {
    throw_internal_error(file.string() + ": " + what + ": " + std::strerror(errno));
}

// Holds an exclusive flock for one scope (released on every path, exceptions included).
struct FlockGuard {
    int fd;
    explicit FlockGuard(int f, const fs::path& file) : fd(f) {
        while (::flock(fd, LOCK_EX) != 0)
            if (errno != EINTR) io_error(file, "cannot lock");
    }
    ~FlockGuard() { ::flock(fd, LOCK_UN); }
};

std::pair<std::string, std::string> key_of(const json& j) {
    return {j.value("participant", std::string()), j.value("stimulus", std::string())};
}

}  // namespace

AnswerLog::AnswerLog(fs::path file) : m_file(std::move(file)) {
    m_fd = ::open(m_file.c_str(), O_RDWR | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
    if (m_fd < 0) io_error(m_file, "cannot open the answer log");
}

AnswerLog::~AnswerLog() {
    if (m_fd >= 0) ::close(m_fd);
}

void AnswerLog::catch_up_locked() {
    struct stat st {};
    if (::fstat(m_fd, &st) != 0) io_error(m_file, "cannot stat");
    // A writer killed mid-line leaves an unterminated tail; it was never acknowledged (the
    // acknowledgement follows the fsync), so cut it before anyone appends after it.
    long long size = st.st_size;
    if (size > 0) {
        char last = 0;
        if (::pread(m_fd, &last, 1, size - 1) != 1) io_error(m_file, "cannot read");
        if (last != '\n') {
            long long cut = size - 1;
            char c = 0;
            while (cut > 0 && ::pread(m_fd, &c, 1, cut - 1) == 1 && c != '\n') --cut;
            if (::ftruncate(m_fd, cut) != 0) io_error(m_file, "cannot cut a torn last line");
            size = cut;
            if (m_scanned > size) m_scanned = size;
        }
    }
    if (size < m_scanned) m_scanned = 0;  // replaced by someone: read it all again
    if (size == m_scanned) return;
    std::string bytes(static_cast<std::size_t>(size - m_scanned), '\0');
    std::size_t got = 0;
    while (got < bytes.size()) {
        const ssize_t r = ::pread(m_fd, bytes.data() + got, bytes.size() - got,
                                  static_cast<off_t>(m_scanned + static_cast<long long>(got)));
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) io_error(m_file, "cannot read");
        got += static_cast<std::size_t>(r);
    }
    std::istringstream lines(bytes);
    std::string line;
    while (std::getline(lines, line)) {
        const json j = json::parse(line, nullptr, false);
        if (!j.is_discarded() && j.is_object()) m_seen.insert(key_of(j));
    }
    m_scanned = size;
}

AnswerLog::Result AnswerLog::append(const Answer& a) {
    const std::string line = answer_json(a).dump() + "\n";
    std::lock_guard<std::mutex> process_lock(m_mutex);
    FlockGuard file_lock(m_fd, m_file);
    catch_up_locked();
    if (m_seen.count({a.participant, a.stimulus})) return Result::Duplicate;
    const ssize_t w = ::write(m_fd, line.data(), line.size());
    if (w != static_cast<ssize_t>(line.size())) {
        const int saved = errno;
        // A short write (disk full) must not leave a torn line behind: cut back to where we were.
        // If even that fails, the unterminated tail is cut by the next append's catch-up.
        [[maybe_unused]] const int ignored = ::ftruncate(m_fd, m_scanned);
        errno = w < 0 ? saved : ENOSPC;
        io_error(m_file, "cannot append the answer");
    }
    if (::fsync(m_fd) != 0) io_error(m_file, "cannot fsync the answer log");
    m_scanned += static_cast<long long>(line.size());
    m_seen.insert({a.participant, a.stimulus});
    return Result::Stored;
}

std::set<std::string> AnswerLog::answered(const std::string& participant) {
    std::lock_guard<std::mutex> process_lock(m_mutex);
    {
        FlockGuard file_lock(m_fd, m_file);
        catch_up_locked();
    }
    std::set<std::string> out;
    for (const auto& [p, s] : m_seen)
        if (p == participant) out.insert(s);
    return out;
}

AnswerFile read_answers(const fs::path& file) {
    AnswerFile out;
    require_regular_file(file);
    std::ifstream in(file, std::ios::binary);
    if (!in) return out;  // nobody has answered yet
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    std::set<std::pair<std::string, std::string>> seen;
    std::size_t pos = 0;
    int line_no = 0;
    while (pos < text.size()) {
        ++line_no;
        const std::size_t nl = text.find('\n', pos);
        const std::string where = file.filename().string() + ":" + std::to_string(line_no) + ": ";
        if (nl == std::string::npos) {
            out.problems.push_back(where +
                                   "unterminated last line skipped (a writer was killed "
                                   "mid-line; it was never acknowledged)");
            break;
        }
        const std::string line = text.substr(pos, nl - pos);
        pos = nl + 1;
        const json j = json::parse(line, nullptr, false);
        if (j.is_discarded() || !j.is_object()) {
            out.problems.push_back(where + "not a JSON object, skipped");
            continue;
        }
        if (!seen.insert(key_of(j)).second) {
            ++out.duplicates;
            continue;
        }
        out.answers.push_back(j);
    }
    return out;
}

}  // namespace iamatree::study
