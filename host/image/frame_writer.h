// FrameWriter: encodes and writes frames off the render thread. A pool of encoder threads (one
// per core by default) takes frames from a bounded queue, so memory stays bounded: submit()
// blocks while the queue is full. Each frame is encoded and written to a hidden file beside its
// target in parallel, then renamed into place in submission order, so files appear (and
// `on_written` is called) in the order they were submitted, and readers never see a partial one.
//
// Thread rules: submit() and finish() are called from one thread (the render thread);
// `on_written` is called on an encoder thread, one call at a time, in submission order.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "image/image.h"

namespace tamarin {

struct FrameWriterOptions {
    int threads = 0;          // encoder threads; 0 = one per core (std::thread::hardware_concurrency)
    int queue_depth = 0;      // frames waiting for an encoder; 0 = as many as there are threads
    SaveOptions save;         // PNG compression level
    std::function<void(const std::filesystem::path&)> on_written;  // after each rename
};

class FrameWriter {
public:
    explicit FrameWriter(FrameWriterOptions options = {});
    ~FrameWriter();  // finishes what was submitted
    FrameWriter(const FrameWriter&) = delete;
    FrameWriter& operator=(const FrameWriter&) = delete;

    // Queues `image` for `file` (.png or .exr, as save_image). The same shared image submitted
    // for several files in a row is encoded once. Blocks while the queue is full. Returns the
    // first error any frame met so far; after an error nothing more is written.
    Status submit(std::shared_ptr<const Image> image, std::filesystem::path file);

    // Waits until every submitted frame is written (or dropped after an error); returns the first
    // error. The writer can take more frames afterwards.
    Status finish();

    int thread_count() const { return static_cast<int>(m_threads.size()); }

private:
    struct Encoded;
    struct Job {
        std::shared_ptr<Encoded> encoded;
        std::filesystem::path file;
        std::size_t sequence = 0;
    };

    void work();
    void process(Job& job);
    void record_error(const Diagnostic& error);  // m_mutex held

    FrameWriterOptions m_options;
    std::vector<std::jthread> m_threads;
    std::mutex m_mutex;
    std::condition_variable m_changed;  // queue, commit turn or error changed
    std::deque<Job> m_queue;
    std::size_t m_queue_limit = 1;
    std::size_t m_submitted = 0;
    std::size_t m_next_commit = 0;      // sequence number whose turn it is to be renamed
    std::shared_ptr<Encoded> m_last;    // what the last submit() encodes, to share with the next
    std::optional<Diagnostic> m_error;
    bool m_stopping = false;
};

}  // namespace tamarin
