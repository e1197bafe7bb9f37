#include "RefinementArena.h"

#include <sys/mman.h>

#include <algorithm>
#include <new>

namespace render {

namespace {
// The first chunk holds a few sets of quarters (most patches of a large scene need few or
// none); each next one doubles, up to the largest.
constexpr size_t kFirstChunk = 16 << 10;
constexpr size_t kLargestChunk = 4 << 20;
constexpr size_t kAlignment = 64;
} // namespace

// Under AddressSanitizer every block comes from the heap, so an overrun of a quarter's net is
// still caught (mapped chunks have no red zones).
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kBlocksFromHeap = true;
#else
constexpr bool kBlocksFromHeap = false;
#endif

RefinementArena::~RefinementArena() {
    for (const Chunk& c : m_chunks) {
        if (kBlocksFromHeap)
            ::operator delete(c.memory, std::align_val_t{kAlignment});
        else
            munmap(c.memory, c.bytes);
    }
}

void* RefinementArena::allocate(size_t bytes) {
    bytes = (bytes + kAlignment - 1) / kAlignment * kAlignment;
    const std::lock_guard lock(m_mutex);
    if (kBlocksFromHeap) {
        void* block = ::operator new(bytes, std::align_val_t{kAlignment});
        m_chunks.push_back({block, bytes});
        m_reserved += bytes;
        return block;
    }
    if (bytes > m_left) {
        const size_t last = m_chunks.empty() ? kFirstChunk / 2 : m_chunks.back().bytes;
        const size_t size = std::max(std::min(2 * last, kLargestChunk), bytes);
        // MAP_POPULATE: the pages are made in one call rather than faulted in one by one.
        void* memory = mmap(nullptr, size, PROT_READ | PROT_WRITE,
                            MAP_PRIVATE | MAP_ANONYMOUS | MAP_POPULATE, -1, 0);
        if (memory == MAP_FAILED)
            throw std::bad_alloc();
        m_chunks.push_back({memory, size});
        m_reserved += size;
        m_next = static_cast<char*>(memory);
        m_left = size;
    }
    void* block = m_next;
    m_next += bytes;
    m_left -= bytes;
    return block;
}

size_t RefinementArena::reservedBytes() const {
    const std::lock_guard lock(m_mutex);
    return m_reserved;
}

} // namespace render
