#include "image/frame_writer.h"

#include <algorithm>
#include <cctype>
#include <string>
#include <system_error>

#include "image/atomic_write.h"
#include "image/png_codec.h"

namespace tamarin {

namespace fs = std::filesystem;

// One image's encoding, shared by the jobs that write it (a static scene writes one image for
// every frame). PNG is encoded once into memory; EXR goes through save_image per file.
struct FrameWriter::Encoded {
    std::shared_ptr<const Image> image;
    std::once_flag once;
    std::optional<Expected<std::vector<std::uint8_t>>> png;
};

namespace {

bool is_png(const fs::path& file) {
    std::string extension = file.extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return extension == ".png";
}

}  // namespace

FrameWriter::FrameWriter(FrameWriterOptions options) : m_options(std::move(options)) {
    int threads = m_options.threads;
    if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    m_queue_limit = static_cast<std::size_t>(m_options.queue_depth > 0 ? m_options.queue_depth : threads);
    m_threads.reserve(threads);
    for (int i = 0; i < threads; ++i) m_threads.emplace_back([this] { work(); });
}

FrameWriter::~FrameWriter() {
    (void)finish();
    {
        std::lock_guard lock(m_mutex);
        m_stopping = true;
    }
    m_changed.notify_all();
    m_threads.clear();  // joins
}

Status FrameWriter::submit(std::shared_ptr<const Image> image, fs::path file) {
    std::unique_lock lock(m_mutex);
    m_changed.wait(lock, [&] { return m_queue.size() < m_queue_limit || m_error; });
    if (m_error) return *m_error;
    if (!m_last || m_last->image != image) {
        m_last = std::make_shared<Encoded>();
        m_last->image = std::move(image);
    }
    m_queue.push_back(Job{m_last, std::move(file), m_submitted++});
    lock.unlock();
    m_changed.notify_all();
    return ok_status();
}

Status FrameWriter::finish() {
    std::unique_lock lock(m_mutex);
    m_changed.wait(lock, [&] { return m_next_commit == m_submitted; });
    m_last.reset();  // the caller may reuse the image's memory for another one
    if (m_error) return *m_error;
    return ok_status();
}

void FrameWriter::record_error(const Diagnostic& error) {
    if (!m_error) m_error = error;
}

void FrameWriter::work() {
    for (;;) {
        std::unique_lock lock(m_mutex);
        m_changed.wait(lock, [&] { return !m_queue.empty() || m_stopping; });
        if (m_queue.empty()) return;  // stopping, and nothing left
        Job job = std::move(m_queue.front());
        m_queue.pop_front();
        lock.unlock();
        m_changed.notify_all();  // a submit() may be waiting for room
        process(job);
    }
}

void FrameWriter::process(Job& job) {
    auto failed = [&] {
        std::lock_guard lock(m_mutex);
        return m_error.has_value();
    };
    // Encode and write to a hidden file beside the target, in parallel with the other threads.
    fs::path temp;
    std::optional<Diagnostic> error;
    if (!failed()) {
        if (auto made = detail::make_parent_folder(job.file); !made) error = made.error();
    }
    if (!error && !failed()) {
        if (is_png(job.file)) {
            Encoded& e = *job.encoded;
            std::call_once(e.once, [&] {
                e.png = detail::encode_png(*e.image, m_options.save.png_compression);
            });
            if (!*e.png) {
                Diagnostic d = e.png->error();
                d.file = job.file.string();
                error = d;
            } else {
                temp = detail::temporary_path(job.file, ".png");
                if (auto written = detail::write_bytes(temp, **e.png); !written) {
                    error = written.error();
                    temp.clear();
                }
            }
        } else {
            // save_image is itself atomic; its target here is our hidden file, renamed in turn.
            temp = detail::temporary_path(job.file, job.file.extension().string());
            if (auto saved = save_image(*job.encoded->image, temp, m_options.save); !saved) {
                Diagnostic d = saved.error();
                d.file = job.file.string();
                error = d;
                temp.clear();
            }
        }
    }

    // Rename into place in submission order.
    std::unique_lock lock(m_mutex);
    m_changed.wait(lock, [&] { return m_next_commit == job.sequence; });
    if (error) record_error(*error);
    if (!temp.empty()) {
        if (m_error) {
            std::error_code ec;
            fs::remove(temp, ec);
        } else if (auto replaced = detail::replace_file(temp, job.file); !replaced) {
            record_error(replaced.error());
        } else if (m_options.on_written) {
            m_options.on_written(job.file);
        }
    }
    ++m_next_commit;
    lock.unlock();
    m_changed.notify_all();
}

}  // namespace tamarin
