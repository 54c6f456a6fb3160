// Frames read back through a ring of pixel-pack buffers, so frame N+1 draws while frame N is
// copied out: glReadPixels into a buffer object returns once the copy is queued (on a GPU the
// DMA runs beside the next draw), and the bytes are taken out — fence waited, buffer mapped,
// copied into the caller's Image — only when the ring needs the slot again or is drained.
// Frames come out in the order they went in. On a software rasteriser (llvmpipe) the read
// completes inside glReadPixels and the ring costs one extra copy of the frame.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "core/diagnostic.h"
#include "gl/gl_handle.h"
#include "image/image.h"

namespace tamarin {

class FrameTarget;

class FrameReadRing {
public:
    explicit FrameReadRing(int depth);  // slots; at least 1
    FrameReadRing(FrameReadRing&& other) noexcept { *this = std::move(other); }
    FrameReadRing& operator=(FrameReadRing&& other) noexcept;
    ~FrameReadRing();

    int depth() const { return static_cast<int>(m_slots.size()); }
    std::size_t queued() const { return m_queued; }
    bool full() const { return m_queued == m_slots.size(); }

    // Queues a read of `target`'s frame; the ring must not be full.
    void queue(const FrameTarget& target, bool alpha);
    // The oldest queued frame, as FrameTarget::read_into() would give it; the ring must not be empty.
    Status take(const FrameTarget& target, Image& image);
    // Forgets queued reads (a reload rebuilt the target, or a replay ended early).
    void discard();

private:
    struct Slot {
        gl::Buffer buffer;
        std::size_t bytes = 0;
        bool alpha = false;
        void* fence = nullptr;  // GLsync of the read, deleted once taken
    };
    std::vector<Slot> m_slots;
    std::size_t m_next = 0;    // the slot the next queue() fills
    std::size_t m_queued = 0;  // the oldest is m_next - m_queued (mod depth)
};

}  // namespace tamarin
