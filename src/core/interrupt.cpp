#include "core/interrupt.h"

#include <unistd.h>

#include <atomic>
#include <climits>
#include <csignal>
#include <cstring>

#include "core/error.h"

namespace iamatree {
namespace {

// Fixed slots, so the handler never touches the heap. A slot is Free, being Written (invisible
// to the handler: the file does not exist yet, per the register-before-create rule) or Ready.
constexpr int kSlots = 64;
enum SlotState : int { Free = 0, Writing = 1, Ready = 2 };

struct TemporarySlot {
    std::atomic<int> state{Free};
    char path[PATH_MAX];
};
TemporarySlot g_temporaries[kSlots];
std::atomic<pid_t> g_children[kSlots];
std::atomic<int> g_signal{0};

static_assert(std::atomic<int>::is_always_lock_free && std::atomic<pid_t>::is_always_lock_free,
              "the signal handler needs lock-free atomics");

extern "C" void on_interrupt(int sig) {
    g_signal.store(sig);
    for (auto& child : g_children) {
        const pid_t pid = child.load();
        if (pid > 0) ::kill(pid, SIGTERM);
    }
    for (auto& slot : g_temporaries)
        if (slot.state.load() == Ready) ::unlink(slot.path);
    ::_exit(128 + sig);
}

}  // namespace

void install_interrupt_handlers() {
    struct sigaction sa {};
    sa.sa_handler = on_interrupt;
    sigemptyset(&sa.sa_mask);
    // Block the other one while the handler runs, so SIGINT during SIGTERM's cleanup cannot
    // re-enter it.
    sigaddset(&sa.sa_mask, SIGTERM);
    sigaddset(&sa.sa_mask, SIGINT);
    sa.sa_flags = 0;
    ::sigaction(SIGTERM, &sa, nullptr);
    ::sigaction(SIGINT, &sa, nullptr);
}

bool interrupted() { return g_signal.load() != 0; }

void register_temporary(const std::string& path) {
    if (path.size() >= PATH_MAX) throw_internal_error("temporary path too long: " + path);
    for (auto& slot : g_temporaries) {
        int expected = Free;
        if (slot.state.compare_exchange_strong(expected, Writing)) {
            std::memcpy(slot.path, path.c_str(), path.size() + 1);
            slot.state.store(Ready);
            return;
        }
    }
    throw_internal_error("more than 64 temporary files open at once");
}

void unregister_temporary(const std::string& path) {
    for (auto& slot : g_temporaries) {
        if (slot.state.load() != Ready || path != slot.path) continue;
        int expected = Ready;
        if (slot.state.compare_exchange_strong(expected, Free)) return;
    }
}

void register_child(pid_t pid) {
    for (auto& child : g_children) {
        pid_t expected = 0;
        if (child.compare_exchange_strong(expected, pid)) return;
    }
    throw_internal_error("more than 64 child processes at once");
}

void unregister_child(pid_t pid) {
    for (auto& child : g_children) {
        pid_t expected = pid;
        if (child.compare_exchange_strong(expected, 0)) return;
    }
}

}  // namespace iamatree
