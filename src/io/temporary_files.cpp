#include "swept/io/temporary_files.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <mutex>

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "swept/io/file_names.h"

namespace swept {

namespace {

constexpr char kHex[] = "0123456789abcdef";
constexpr std::string_view kPrefix = ".swept-";
constexpr std::string_view kSuffix = ".tmp";

std::int64_t nowNanoseconds() noexcept {
    timespec t{};
    ::clock_gettime(CLOCK_REALTIME, &t);
    return std::int64_t(t.tv_sec) * 1000000000 + t.tv_nsec;
}

const std::int64_t kProcessStart = nowNanoseconds();

void appendHex(std::string& out, std::uint32_t v, int digits) {
    for (int shift = 4 * (digits - 1); shift >= 0; shift -= 4) out += kHex[(v >> shift) & 0xF];
}

bool readHex(std::string_view s, std::uint32_t& v) noexcept {
    v = 0;
    for (char c : s) {
        int d = -1;
        if (c >= '0' && c <= '9') d = c - '0';
        if (c >= 'a' && c <= 'f') d = c - 'a' + 10;
        if (d < 0) return false;
        v = (v << 4) | std::uint32_t(d);
    }
    return true;
}

// ---------------------------------------------------------------------------
// The registry. A signal handler may run at any point of the code below, on
// this thread or another, so what it reads is published through atomics and
// never freed: folders in a table of fixed buffers that only grows, and
// temporaries in slots of fixed buffers, each guarded by a sequence number
// (odd while the slot changes; the handler skips a slot whose number was odd
// or changed while it read it). Normal code changes the registry under a
// mutex; the handler takes no lock and allocates nothing.

constexpr std::size_t kFolderBytes = PATH_MAX;
constexpr std::size_t kNameBytes = 64;  ///< a temporary's file name, NUL included
constexpr std::size_t kFoldersPerBlock = 8;
constexpr std::size_t kSlotsPerBlock = 256;

struct FolderBlock {
    struct Folder {
        std::atomic<bool> ready{false};
        char path[kFolderBytes];
    } folders[kFoldersPerBlock];
    std::atomic<FolderBlock*> next{nullptr};
};

struct Slot {
    std::atomic<std::uint32_t> sequence{0};
    std::atomic<bool> live{false};
    std::atomic<std::uint32_t> folder{0};
    std::atomic<char> name[kNameBytes];
};

struct SlotBlock {
    Slot slots[kSlotsPerBlock];
    std::atomic<SlotBlock*> next{nullptr};
};

std::atomic<FolderBlock*> gFolders{nullptr};
std::atomic<SlotBlock*> gSlots{nullptr};
std::atomic<std::size_t> gLive{0};

std::mutex& registryMutex() {
    static std::mutex m;
    return m;
}
std::size_t gFolderCount = 0;  // under the mutex
std::size_t gSlotCount = 0;    // under the mutex

/// Appends `block` at the end of a chain (under the mutex).
template <class Block>
void appendBlock(std::atomic<Block*>& head, Block* block) {
    std::atomic<Block*>* link = &head;
    while (Block* b = link->load(std::memory_order_acquire)) link = &b->next;
    link->store(block, std::memory_order_release);
}

template <class Block>
Block* blockAt(std::atomic<Block*>& head, std::size_t index) {
    Block* b = head.load(std::memory_order_acquire);
    for (std::size_t k = 0; k < index && b; ++k) b = b->next.load(std::memory_order_acquire);
    return b;
}

/// The index of `folder` in the table, added if new (under the mutex); -1 if too long.
long folderIndex(const std::string& folder) {
    if (folder.size() >= kFolderBytes) return -1;
    for (std::size_t i = 0; i < gFolderCount; ++i) {
        FolderBlock* b = blockAt(gFolders, i / kFoldersPerBlock);
        if (folder == b->folders[i % kFoldersPerBlock].path) return long(i);
    }
    if (gFolderCount % kFoldersPerBlock == 0) appendBlock(gFolders, new FolderBlock);  // never freed
    FolderBlock* b = blockAt(gFolders, gFolderCount / kFoldersPerBlock);
    FolderBlock::Folder& f = b->folders[gFolderCount % kFoldersPerBlock];
    std::memcpy(f.path, folder.c_str(), folder.size() + 1);
    f.ready.store(true, std::memory_order_release);
    return long(gFolderCount++);
}

Slot* slotAt(long handle) {
    SlotBlock* b = blockAt(gSlots, std::size_t(handle) / kSlotsPerBlock);
    return b ? &b->slots[std::size_t(handle) % kSlotsPerBlock] : nullptr;
}

/// Unlinks every registered temporary: async-signal-safe (atomics, a stack
/// buffer and unlink(2) only).
void unlinkRegistered() noexcept {
    char path[kFolderBytes + kNameBytes + 1];
    for (SlotBlock* b = gSlots.load(std::memory_order_acquire); b; b = b->next.load(std::memory_order_acquire)) {
        for (Slot& s : b->slots) {
            const std::uint32_t before = s.sequence.load(std::memory_order_acquire);
            if ((before & 1u) != 0 || !s.live.load(std::memory_order_relaxed)) continue;
            const std::uint32_t folder = s.folder.load(std::memory_order_relaxed);
            char name[kNameBytes];
            for (std::size_t k = 0; k < kNameBytes; ++k) name[k] = s.name[k].load(std::memory_order_relaxed);
            std::atomic_thread_fence(std::memory_order_acquire);
            if (s.sequence.load(std::memory_order_relaxed) != before) continue;
            FolderBlock* fb = gFolders.load(std::memory_order_acquire);
            for (std::uint32_t k = 0; fb && k < folder / kFoldersPerBlock; ++k)
                fb = fb->next.load(std::memory_order_acquire);
            if (!fb) continue;
            const FolderBlock::Folder& f = fb->folders[folder % kFoldersPerBlock];
            if (!f.ready.load(std::memory_order_acquire)) continue;
            std::size_t n = 0;
            for (const char* p = f.path; *p && n < kFolderBytes; ++p) path[n++] = *p;
            if (n > 0 && path[n - 1] != '/') path[n++] = '/';
            for (std::size_t k = 0; k < kNameBytes && name[k]; ++k) path[n++] = name[k];
            path[n] = '\0';
            ::unlink(path);
        }
    }
}

// The signals whose default action ends the process, and that a handler can catch.
constexpr int kFatalSignals[] = {SIGINT,    SIGTERM, SIGHUP,  SIGQUIT, SIGPIPE, SIGALRM, SIGUSR1, SIGUSR2, SIGXCPU,
                                 SIGVTALRM, SIGABRT, SIGSEGV, SIGBUS,  SIGFPE,  SIGILL,  SIGTRAP, SIGSYS};

extern "C" void removeTemporariesAndDie(int signal) {
    const int saved = errno;
    unlinkRegistered();
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    ::sigaction(signal, &dfl, nullptr);
    // Pending until the handler returns (the signal is blocked while it
    // runs); then its default action ends the process. A fault returns to
    // the faulting instruction, which faults again under the default action.
    ::raise(signal);
    errno = saved;
}

extern "C" void removeTemporariesAtExit() { unlinkRegistered(); }

void installHandlers() {
    struct sigaction action {};
    action.sa_handler = removeTemporariesAndDie;
    sigemptyset(&action.sa_mask);
    for (int s : kFatalSignals) sigaddset(&action.sa_mask, s);  // one cleanup at a time
    for (int s : kFatalSignals) {
        struct sigaction old {};
        if (::sigaction(s, nullptr, &old) == 0 && !(old.sa_flags & SA_SIGINFO) && old.sa_handler == SIG_DFL)
            ::sigaction(s, &action, nullptr);
    }
    struct sigaction old {};
    if (::sigaction(SIGXFSZ, nullptr, &old) == 0 && !(old.sa_flags & SA_SIGINFO) && old.sa_handler == SIG_DFL) {
        struct sigaction ignore {};
        ignore.sa_handler = SIG_IGN;
        sigemptyset(&ignore.sa_mask);
        ::sigaction(SIGXFSZ, &ignore, nullptr);
    }
    std::atexit(removeTemporariesAtExit);
}

}  // namespace

std::uint32_t targetNameHash(std::string_view targetName) noexcept {
    const std::uint64_t h = fnv1a64(targetName);
    return std::uint32_t(h ^ (h >> 32));
}

std::string temporaryName(std::string_view targetName, std::uint32_t pid, std::uint32_t n) {
    std::string out(kPrefix);
    appendHex(out, targetNameHash(targetName), 8);
    out += '-';
    appendHex(out, pid, 8);
    out += '-';
    appendHex(out, n & 0xFFFFu, 4);
    out += kSuffix;
    return out;
}

TemporaryNameParts parseTemporaryName(std::string_view name) noexcept {
    TemporaryNameParts parts;
    if (name.size() != kTemporaryNameLength || name.substr(0, kPrefix.size()) != kPrefix ||
        name.substr(name.size() - kSuffix.size()) != kSuffix)
        return parts;
    const std::string_view body = name.substr(kPrefix.size(), name.size() - kPrefix.size() - kSuffix.size());
    // TTTTTTTT-PPPPPPPP-NNNN
    if (body.size() != 22 || body[8] != '-' || body[17] != '-') return parts;
    parts.ok = readHex(body.substr(0, 8), parts.targetHash) && readHex(body.substr(9, 8), parts.pid) &&
               readHex(body.substr(18, 4), parts.counter);
    return parts;
}

long registerTemporary(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    const std::string folder = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
    const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
    if (name.empty() || name.size() >= kNameBytes) return -1;
    const std::lock_guard<std::mutex> lock(registryMutex());
    static bool installed = false;
    if (!installed) {
        installHandlers();
        installed = true;
    }
    const long dir = folderIndex(folder);
    if (dir < 0) return -1;
    long handle = -1;
    for (std::size_t i = 0; i < gSlotCount && handle < 0; ++i)
        if (!slotAt(long(i))->live.load(std::memory_order_relaxed)) handle = long(i);
    if (handle < 0) {
        if (gSlotCount % kSlotsPerBlock == 0) appendBlock(gSlots, new SlotBlock);  // never freed
        handle = long(gSlotCount++);
    }
    Slot& s = *slotAt(handle);
    s.sequence.fetch_add(1, std::memory_order_acq_rel);  // odd: changing
    s.folder.store(std::uint32_t(dir), std::memory_order_relaxed);
    for (std::size_t k = 0; k < kNameBytes; ++k)
        s.name[k].store(k < name.size() ? name[k] : '\0', std::memory_order_relaxed);
    s.live.store(true, std::memory_order_relaxed);
    s.sequence.fetch_add(1, std::memory_order_release);  // even: stable
    gLive.fetch_add(1, std::memory_order_relaxed);
    return handle;
}

void unregisterTemporary(long handle) noexcept {
    if (handle < 0) return;
    const std::lock_guard<std::mutex> lock(registryMutex());
    Slot* s = slotAt(handle);
    if (!s || !s->live.load(std::memory_order_relaxed)) return;
    s->sequence.fetch_add(1, std::memory_order_acq_rel);
    s->live.store(false, std::memory_order_relaxed);
    s->sequence.fetch_add(1, std::memory_order_release);
    gLive.fetch_sub(1, std::memory_order_relaxed);
}

std::size_t registeredTemporaryCount() noexcept { return gLive.load(std::memory_order_relaxed); }

std::int64_t processStartNanoseconds() noexcept { return kProcessStart; }

std::size_t removeStaleTemporaries(const std::string& folder, const std::vector<std::string>& targetNames,
                                   std::int64_t notAfterNanoseconds) {
    std::vector<std::uint32_t> hashes;
    for (const std::string& t : targetNames) hashes.push_back(targetNameHash(t));
    std::sort(hashes.begin(), hashes.end());
    DIR* dir = ::opendir(folder.empty() ? "." : folder.c_str());
    if (!dir) return 0;
    const auto self = std::uint32_t(::getpid());
    std::size_t removed = 0;
    while (const dirent* e = ::readdir(dir)) {
        const TemporaryNameParts parts = parseTemporaryName(e->d_name);
        if (!parts.ok || parts.pid == self || !std::binary_search(hashes.begin(), hashes.end(), parts.targetHash))
            continue;
        if (parts.pid == 0 || parts.pid > std::uint32_t(INT_MAX)) continue;
        if (::kill(pid_t(parts.pid), 0) == 0 || errno != ESRCH) continue;  // its writer may still run
        struct stat st {};
        if (::fstatat(::dirfd(dir), e->d_name, &st, AT_SYMLINK_NOFOLLOW) != 0 || !S_ISREG(st.st_mode)) continue;
        const std::int64_t modified = std::int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
        if (modified >= notAfterNanoseconds) continue;
        if (::unlinkat(::dirfd(dir), e->d_name, 0) == 0) ++removed;
    }
    ::closedir(dir);
    return removed;
}

}  // namespace swept
