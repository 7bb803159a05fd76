// The replacements of operator new/delete and of the C allocator that count allocations
// (AllocationCounter.hpp explains why they apply to the whole process).
#include "AllocationCounter.hpp"

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>

#include <execinfo.h>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define OPENFVP_ALLOCATION_COUNTER_OFF 1
#endif
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) ||                         \
    __has_feature(memory_sanitizer) || __has_feature(leak_sanitizer)
#define OPENFVP_ALLOCATION_COUNTER_OFF 1
#endif
#endif

namespace {

std::atomic<int> activeScopes{0};
std::atomic<std::int64_t> newCount{0}, mallocCount{0}, freeCount{0};
std::atomic<long> backtracesLeft{0};
/// Set while this thread prints a backtrace: what backtrace() allocates is not the code's.
thread_local bool inCounter = false;

void printBacktrace(const char* kind) {
    inCounter = true;
    void* frames[48];
    const int n = backtrace(frames, 48);
    static const char header[] = "\n---- allocation counted (";
    [[maybe_unused]] ssize_t w = ::write(STDERR_FILENO, header, sizeof(header) - 1);
    std::size_t len = 0;
    while (kind[len] != '\0')
        ++len;
    w = ::write(STDERR_FILENO, kind, len);
    w = ::write(STDERR_FILENO, ")\n", 2);
    backtrace_symbols_fd(frames + 2, n > 2 ? n - 2 : 0, STDERR_FILENO); // without the counter
    inCounter = false;
}

inline void count(std::atomic<std::int64_t>& counter, const char* kind) {
    if (activeScopes.load(std::memory_order_relaxed) == 0 || inCounter)
        return;
    counter.fetch_add(1, std::memory_order_relaxed);
    if (backtracesLeft.load(std::memory_order_relaxed) > 0 &&
        backtracesLeft.fetch_sub(1, std::memory_order_relaxed) > 0)
        printBacktrace(kind);
}

inline void countFree(void* p) {
    if (p != nullptr && activeScopes.load(std::memory_order_relaxed) > 0 && !inCounter)
        freeCount.fetch_add(1, std::memory_order_relaxed);
}

} // namespace

namespace fvp::test {

bool AllocationScope::available() {
#ifdef OPENFVP_ALLOCATION_COUNTER_OFF
    return false;
#else
    return true;
#endif
}

AllocationScope::AllocationScope() {
    // The budget of backtraces is read once, for the first scope of the process.
    static const bool backtracesRead = [] {
        const char* env = std::getenv("OPENFVP_ALLOCATION_BACKTRACE");
        const long n = env ? std::strtol(env, nullptr, 10) : 0;
        if (n > 0) {
            void* frames[4];
            backtrace(frames, 4); // loads libgcc_s now, not inside the scope
        }
        backtracesLeft.store(n > 0 ? n : 0);
        return true;
    }();
    (void)backtracesRead;
    start_ = AllocationCounts{newCount.load(), mallocCount.load(), freeCount.load()};
    activeScopes.fetch_add(1);
}

AllocationScope::~AllocationScope() {
    activeScopes.fetch_sub(1);
}

AllocationCounts AllocationScope::counts() const {
    return AllocationCounts{newCount.load() - start_.operatorNew,
                            mallocCount.load() - start_.malloc,
                            freeCount.load() - start_.deallocations};
}

} // namespace fvp::test

#ifndef OPENFVP_ALLOCATION_COUNTER_OFF

// -- glibc's allocator under its internal names (exported by libc.so.6 since glibc 2.2.5) ------
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void* __libc_valloc(std::size_t size);
void* __libc_pvalloc(std::size_t size);
void __libc_free(void* p);
}

// -- the C allocator -----------------------------------------------------------------------------
extern "C" {

void* malloc(std::size_t size) noexcept {
    count(mallocCount, "malloc");
    return __libc_malloc(size);
}

void* calloc(std::size_t n, std::size_t size) noexcept {
    count(mallocCount, "calloc");
    return __libc_calloc(n, size);
}

void* realloc(void* p, std::size_t size) noexcept {
    count(mallocCount, "realloc");
    return __libc_realloc(p, size);
}

void* reallocarray(void* p, std::size_t n, std::size_t size) noexcept {
    count(mallocCount, "reallocarray");
    std::size_t bytes = 0;
    if (__builtin_mul_overflow(n, size, &bytes)) {
        errno = ENOMEM;
        return nullptr;
    }
    return __libc_realloc(p, bytes);
}

void* memalign(std::size_t alignment, std::size_t size) noexcept {
    count(mallocCount, "memalign");
    return __libc_memalign(alignment, size);
}

void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
    count(mallocCount, "aligned_alloc");
    return __libc_memalign(alignment, size);
}

int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
    count(mallocCount, "posix_memalign");
    if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0 || alignment == 0)
        return EINVAL;
    void* p = __libc_memalign(alignment, size);
    if (p == nullptr)
        return ENOMEM;
    *out = p;
    return 0;
}

void* valloc(std::size_t size) noexcept {
    count(mallocCount, "valloc");
    return __libc_valloc(size);
}

void* pvalloc(std::size_t size) noexcept {
    count(mallocCount, "pvalloc");
    return __libc_pvalloc(size);
}

void free(void* p) noexcept {
    countFree(p);
    __libc_free(p);
}

} // extern "C"

// -- the replaceable global allocation functions -------------------------------------------------
namespace {

void* allocate(std::size_t size, std::size_t alignment) {
    count(newCount, "operator new");
    if (size == 0)
        size = 1;
    for (;;) {
        void* p = alignment > __STDCPP_DEFAULT_NEW_ALIGNMENT__ ? __libc_memalign(alignment, size)
                                                               : __libc_malloc(size);
        if (p != nullptr)
            return p;
        const std::new_handler handler = std::get_new_handler();
        if (handler == nullptr)
            throw std::bad_alloc();
        handler();
    }
}

void* allocateNoThrow(std::size_t size, std::size_t alignment) noexcept {
    try {
        return allocate(size, alignment);
    } catch (...) {
        return nullptr;
    }
}

void deallocate(void* p) noexcept {
    countFree(p);
    __libc_free(p);
}

constexpr std::size_t plain = __STDCPP_DEFAULT_NEW_ALIGNMENT__;

} // namespace

void* operator new(std::size_t size) {
    return allocate(size, plain);
}
void* operator new[](std::size_t size) {
    return allocate(size, plain);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
    return allocateNoThrow(size, plain);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
    return allocateNoThrow(size, plain);
}
void* operator new(std::size_t size, std::align_val_t a) {
    return allocate(size, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t size, std::align_val_t a) {
    return allocate(size, static_cast<std::size_t>(a));
}
void* operator new(std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept {
    return allocateNoThrow(size, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept {
    return allocateNoThrow(size, static_cast<std::size_t>(a));
}

void operator delete(void* p) noexcept {
    deallocate(p);
}
void operator delete[](void* p) noexcept {
    deallocate(p);
}
void operator delete(void* p, std::size_t) noexcept {
    deallocate(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    deallocate(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
    deallocate(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
    deallocate(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
    deallocate(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
    deallocate(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
    deallocate(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
    deallocate(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
    deallocate(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
    deallocate(p);
}

#endif // OPENFVP_ALLOCATION_COUNTER_OFF
