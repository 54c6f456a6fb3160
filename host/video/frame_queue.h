// OrderedQueue: frames consumed in submission order on one thread beside the render thread
// (a video's encoder, the stdout stream), behind a bounded queue so memory stays bounded.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "image/image.h"

namespace tamarin {

// Frames consumed in submission order on one thread. push() blocks while `depth` frames wait;
// after the consumer's first error nothing more is consumed and every call returns it.
class OrderedQueue {
public:
    using Consumer = std::function<Status(const Image&)>;
    explicit OrderedQueue(std::size_t depth) : m_depth(depth), m_thread([this] { work(); }) {}
    ~OrderedQueue() {
        {
            std::lock_guard lock(m_mutex);
            m_stopping = true;
        }
        m_changed.notify_all();
    }
    OrderedQueue(const OrderedQueue&) = delete;
    OrderedQueue& operator=(const OrderedQueue&) = delete;

    Status push(std::shared_ptr<const Image> image, const Consumer* consumer) {
        std::unique_lock lock(m_mutex);
        m_changed.wait(lock, [&] { return m_queue.size() < m_depth || m_error; });
        if (m_error) return *m_error;
        m_queue.push_back({std::move(image), consumer});
        lock.unlock();
        m_changed.notify_all();
        return ok_status();
    }

    // Waits until every pushed frame is consumed; the first error.
    Status drain() {
        std::unique_lock lock(m_mutex);
        m_changed.wait(lock, [&] { return m_queue.empty() && !m_busy; });
        if (m_error) return *m_error;
        return ok_status();
    }

    // Runs `step` on the consumer thread's side of the lock, after the queue drained (a video's
    // finish() must not overlap a write()).
    Status run_drained(const std::function<Status()>& step) {
        if (auto drained = drain(); !drained) return drained;
        Status result = step();
        if (!result) {
            std::lock_guard lock(m_mutex);
            if (!m_error) m_error = result.error();
        }
        return result;
    }

    Status error() {
        std::lock_guard lock(m_mutex);
        if (m_error) return *m_error;
        return ok_status();
    }

    // Forgets an error (a technique's video failed; the next technique's may still be written).
    void clear_error() {
        std::lock_guard lock(m_mutex);
        m_error.reset();
    }

private:
    struct Item {
        std::shared_ptr<const Image> image;
        const Consumer* consumer;
    };

    void work() {
        for (;;) {
            std::unique_lock lock(m_mutex);
            m_changed.wait(lock, [&] { return !m_queue.empty() || m_stopping; });
            if (m_queue.empty()) return;
            Item item = std::move(m_queue.front());
            m_queue.pop_front();
            m_busy = true;
            const bool failed = m_error.has_value();
            lock.unlock();
            m_changed.notify_all();
            std::optional<Diagnostic> error;
            if (!failed) {
                if (auto consumed = (*item.consumer)(*item.image); !consumed) error = consumed.error();
            }
            item.image.reset();  // the render thread may recycle it now
            lock.lock();
            if (error && !m_error) m_error = std::move(error);
            m_busy = false;
            lock.unlock();
            m_changed.notify_all();
        }
    }

    std::size_t m_depth;
    std::mutex m_mutex;
    std::condition_variable m_changed;
    std::deque<Item> m_queue;
    bool m_busy = false;
    bool m_stopping = false;
    std::optional<Diagnostic> m_error;
    std::jthread m_thread;  // last: started after, and joined before, the members it uses
};

}  // namespace tamarin
