#pragma once
// Where a patch's quarters live: one patch's refinement is made a set of quarters at a time
// while the first frames trace, thousands of small blocks. From malloc each block cost more than
// making it (heap growth and a page fault per 4 KB); here blocks are cut from chunks that grow
// geometrically and are mapped with their pages populated in one call. Freed all at once with
// the patch's pieces.
#include <cstddef>
#include <mutex>
#include <vector>

namespace render {

class RefinementArena {
public:
    RefinementArena() = default;
    RefinementArena(const RefinementArena&) = delete;
    RefinementArena& operator=(const RefinementArena&) = delete;
    ~RefinementArena();
    // `bytes` of storage aligned to 64, valid until the arena goes; thread-safe.
    void* allocate(size_t bytes);
    // Bytes mapped so far.
    size_t reservedBytes() const;

private:
    struct Chunk {
        void* memory;
        size_t bytes;
    };
    mutable std::mutex m_mutex;
    std::vector<Chunk> m_chunks;
    char* m_next = nullptr;
    size_t m_left = 0;
    size_t m_reserved = 0;
};

} // namespace render
