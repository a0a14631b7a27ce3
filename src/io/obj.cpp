#include "swept/io/obj.h"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <memory>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

#include "swept/io/printable.h"
#include "swept/math/parallel.h"

namespace swept {

namespace {
constexpr std::size_t kBufferSize = std::size_t(1) << 20;
constexpr std::size_t kLineMax = 256;  // longest line written between reserveLine() calls
}  // namespace

ObjWriter::ObjWriter(std::ostream& out, ObjFlavor flavor)
    : out_(out), flavor_(flavor), buffer_(kBufferSize + kLineMax), cursor_(buffer_.data()) {}

ObjWriter::~ObjWriter() { flush(); }

void ObjWriter::flush() {
    const std::size_t used = static_cast<std::size_t>(cursor_ - buffer_.data());
    if (used > 0) out_.write(buffer_.data(), static_cast<std::streamsize>(used));
    cursor_ = buffer_.data();
}

void ObjWriter::reserveLine() {
    if (static_cast<std::size_t>(cursor_ - buffer_.data()) >= kBufferSize) flush();
}

bool ObjWriter::finish() {
    flush();
    out_.flush();
    return static_cast<bool>(out_);
}

void ObjWriter::put(std::string_view s) {
    // Names and comments may be long: write them through in pieces.
    while (!s.empty()) {
        reserveLine();
        const std::size_t room = kBufferSize + kLineMax - static_cast<std::size_t>(cursor_ - buffer_.data());
        const std::size_t n = s.size() < room ? s.size() : room;
        std::memcpy(cursor_, s.data(), n);
        cursor_ += n;
        s.remove_prefix(n);
    }
}

namespace {

/// Records (lines) formatted a chunk at a time: each chunk into a buffer of
/// its own, on as many threads as threadCount() allows, and the buffers
/// written to the stream in order by the calling thread. A record's text
/// depends on nothing but the record, so the bytes are the same for any
/// thread count.
constexpr std::size_t kChunkRecords = 4096;
constexpr std::size_t kChunkBytes = kChunkRecords * kLineMax;
constexpr unsigned kMaxFormatters = 16;  // past the rate of any file system

unsigned formattersFor(std::size_t chunks) {
    return static_cast<unsigned>(std::min<std::size_t>({threadCount(), kMaxFormatters, chunks}));
}

/// format(k, p) writes record k at p (at most kLineMax bytes) and returns
/// the end.
template <class Format>
void streamRecords(std::ostream& out, std::size_t n, const Format& format) {
    const std::size_t chunks = (n + kChunkRecords - 1) / kChunkRecords;
    auto formatChunk = [&](std::size_t c, char* to) {
        const std::size_t end = std::min(n, (c + 1) * kChunkRecords);
        char* p = to;
        for (std::size_t k = c * kChunkRecords; k < end; ++k) p = format(k, p);
        return static_cast<std::size_t>(p - to);
    };
    const unsigned formatters = formattersFor(chunks);
    if (formatters <= 1) {
        const std::unique_ptr<char[]> buffer(new char[kChunkBytes]);
        for (std::size_t c = 0; c < chunks; ++c)
            out.write(buffer.get(), static_cast<std::streamsize>(formatChunk(c, buffer.get())));
        return;
    }
    // A ring of slots: chunk c goes into slot c % slots once chunk
    // c - slots is written.
    const std::size_t slots = formatters + 2;
    struct Slot {
        std::unique_ptr<char[]> bytes;
        std::size_t size = 0;
        std::size_t chunk = SIZE_MAX;  ///< the chunk it holds, once formatted
    };
    std::vector<Slot> ring(slots);
    for (Slot& slot : ring) slot.bytes.reset(new char[kChunkBytes]);
    std::mutex lock;
    std::condition_variable formatted, freed;
    std::size_t written = 0;  // chunks written, in order
    std::atomic<std::size_t> next{0};
    auto formatter = [&] {
        for (std::size_t c; (c = next.fetch_add(1)) < chunks;) {
            Slot& slot = ring[c % slots];
            {
                std::unique_lock<std::mutex> hold(lock);
                freed.wait(hold, [&] { return written + slots > c; });
            }
            const std::size_t size = formatChunk(c, slot.bytes.get());
            {
                const std::lock_guard<std::mutex> hold(lock);
                slot.size = size;
                slot.chunk = c;
            }
            formatted.notify_one();
        }
    };
    std::vector<std::thread> threads;
    for (unsigned t = 0; t < formatters; ++t) {
        try {
            threads.emplace_back(formatter);
        } catch (const std::system_error&) {
            break;
        }
    }
    if (threads.empty()) formatter();  // no thread to be had: all on this one, then written below
    for (std::size_t c = 0; c < chunks; ++c) {
        Slot& slot = ring[c % slots];
        {
            std::unique_lock<std::mutex> hold(lock);
            formatted.wait(hold, [&] { return slot.chunk == c; });
        }
        out.write(slot.bytes.get(), static_cast<std::streamsize>(slot.size));
        {
            const std::lock_guard<std::mutex> hold(lock);
            written = c + 1;
        }
        freed.notify_all();
    }
    for (std::thread& t : threads) t.join();
}

char* putFloat(char* p, float v, ObjFlavor flavor) {
    char* end = p + 32;
    return flavor == ObjFlavor::Swept
               ? std::to_chars(p, end, v).ptr
               : std::to_chars(p, end, static_cast<double>(v), std::chars_format::general, 6).ptr;
}

char* putIndex(char* p, std::uint64_t i) { return std::to_chars(p, p + 24, i).ptr; }

/// `tag` x y z, a line.
char* putVec3(char* p, std::string_view tag, const glm::vec3& v, ObjFlavor flavor) {
    std::memcpy(p, tag.data(), tag.size());
    p = putFloat(p + tag.size(), v.x, flavor);
    *p++ = ' ';
    p = putFloat(p, v.y, flavor);
    *p++ = ' ';
    p = putFloat(p, v.z, flavor);
    *p++ = '\n';
    return p;
}

}  // namespace

std::size_t objWriterBufferBytes() noexcept {
    // The chunk buffers are sized for lines of kLineMax bytes, but only the
    // bytes written are ever touched: 80 a line covers every line of a mesh
    // with fewer than 10^7 vertices (a face line with uvs is 2 + 3·(3·7 + 3)).
    constexpr std::size_t kTouched = kChunkRecords * 80;
    const unsigned formatters = formattersFor(SIZE_MAX);
    return kBufferSize + kLineMax + (formatters <= 1 ? 1 : formatters + 2) * kTouched;
}

void ObjWriter::comment(std::string_view text) {
    if (flavor_ != ObjFlavor::Swept) return;
    put("# ");
    put(printableText(text));  // one line, whatever the text holds
    put("\n");
}

void ObjWriter::write(const Mesh& mesh, std::string_view name) {
    const bool course = flavor_ == ObjFlavor::Mit6837;
    const ObjFlavor flavor = flavor_;
    if (!name.empty()) {
        put("o ");
        put(printableText(name));  // no newline, NUL or control character in the line
        put("\n");
    }
    // The records go to the stream in chunks after what is buffered.
    auto records = [&](std::size_t n, const auto& format) {
        flush();
        streamRecords(out_, n, format);
    };
    const std::string_view vertex = course ? "v  " : "v ";
    records(mesh.positions.size(),
            [&](std::size_t k, char* p) { return putVec3(p, vertex, mesh.positions[k], flavor); });
    auto normals = [&] {
        records(mesh.normals.size(),
                [&](std::size_t k, char* p) { return putVec3(p, "vn ", mesh.normals[k], flavor); });
    };
    if (course) {
        normals();
        // The course writes a single dummy texture coordinate per file.
        put("vt  0 0 0\n");
    } else {
        records(mesh.uvs.size(), [&](std::size_t k, char* p) {
            std::memcpy(p, "vt ", 3);
            p = putFloat(p + 3, mesh.uvs[k].x, flavor);
            *p++ = ' ';
            p = putFloat(p, mesh.uvs[k].y, flavor);
            *p++ = '\n';
            return p;
        });
        normals();
    }

    const bool uvs = !course && !mesh.uvs.empty();
    const std::uint64_t courseUv = uvBase_ + 1;
    const std::uint64_t vertexBase = vertexBase_ + 1, normalBase = normalBase_ + 1, uvBase = uvBase_ + 1;
    records(mesh.triangleCount(), [&](std::size_t f, char* p) {
        *p++ = 'f';
        if (course) *p++ = ' ';
        for (std::size_t k = 0; k < 3; ++k) {
            const std::size_t c = 3 * f + k;
            *p++ = ' ';
            p = putIndex(p, vertexBase + mesh.indices[c]);
            *p++ = '/';
            if (course)
                p = putIndex(p, courseUv);
            else if (uvs)
                p = putIndex(p, uvBase + mesh.uvIndex(c));
            *p++ = '/';
            p = putIndex(p, normalBase + mesh.normalIndex(c));
        }
        if (course) *p++ = ' ';
        *p++ = '\n';
        return p;
    });
    vertexBase_ += mesh.positions.size();
    normalBase_ += mesh.normals.size();
    uvBase_ += course ? 1 : mesh.uvs.size();
}

}  // namespace swept
