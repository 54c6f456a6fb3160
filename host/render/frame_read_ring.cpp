#include "render/frame_read_ring.h"

#include <epoxy/gl.h>

#include "render/frame_target.h"

namespace tamarin {

namespace {
void delete_fence(void*& fence) {
    if (fence) glDeleteSync(static_cast<GLsync>(fence));
    fence = nullptr;
}
}  // namespace

FrameReadRing::FrameReadRing(int depth) : m_slots(static_cast<std::size_t>(depth < 1 ? 1 : depth)) {}

FrameReadRing::~FrameReadRing() { discard(); }

FrameReadRing& FrameReadRing::operator=(FrameReadRing&& other) noexcept {
    if (this == &other) return *this;
    discard();  // this ring's fences; the buffers go with the vector
    m_slots = std::move(other.m_slots);
    m_next = std::exchange(other.m_next, 0);
    m_queued = std::exchange(other.m_queued, 0);
    other.m_slots.clear();
    return *this;
}

void FrameReadRing::discard() {
    for (Slot& slot : m_slots) delete_fence(slot.fence);
    m_queued = 0;
}

void FrameReadRing::queue(const FrameTarget& target, bool alpha) {
    Slot& slot = m_slots[m_next];
    const std::size_t bytes = target.frame_bytes(alpha);
    if (!slot.buffer || slot.bytes != bytes) {
        // Immutable storage the CPU maps for reading: the driver can place it where a read-back
        // lands fastest (GL 4.4 buffer storage, core in the 4.5 contexts Tamarin opens).
        slot.buffer = gl::Buffer::create();
        glNamedBufferStorage(slot.buffer.name(), static_cast<GLsizeiptr>(bytes), nullptr, GL_MAP_READ_BIT);
        slot.bytes = bytes;
    }
    slot.alpha = alpha;
    target.read_into_buffer(slot.buffer.name(), alpha);
    delete_fence(slot.fence);
    slot.fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    m_next = (m_next + 1) % m_slots.size();
    ++m_queued;
}

Status FrameReadRing::take(const FrameTarget& target, Image& image) {
    Slot& slot = m_slots[(m_next + m_slots.size() - m_queued) % m_slots.size()];
    --m_queued;
    if (slot.fence) {
        // Flushes once, then waits without a limit: a frame that never finishes is the
        // watchdog's to end (its stage spans this wait), not a timeout's here.
        GLenum waited = glClientWaitSync(static_cast<GLsync>(slot.fence), GL_SYNC_FLUSH_COMMANDS_BIT, GL_TIMEOUT_IGNORED);
        delete_fence(slot.fence);
        if (waited == GL_WAIT_FAILED) return Diagnostic::error("the GL driver failed waiting for a frame's read-back");
    }
    const void* bytes = glMapNamedBufferRange(slot.buffer.name(), 0, static_cast<GLsizeiptr>(slot.bytes), GL_MAP_READ_BIT);
    if (!bytes) return Diagnostic::error("the GL driver could not map a frame's read-back buffer");
    target.image_from_bytes(bytes, image, slot.alpha);
    glUnmapNamedBuffer(slot.buffer.name());
    return ok_status();
}

}  // namespace tamarin
