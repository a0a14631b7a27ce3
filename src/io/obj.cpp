#include "swept/io/obj.h"

#include <charconv>
#include <cstring>

#include "swept/io/printable.h"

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

void ObjWriter::putFloat(float v) {
    char* end = buffer_.data() + buffer_.size();
    cursor_ = flavor_ == ObjFlavor::Swept
                  ? std::to_chars(cursor_, end, v).ptr
                  : std::to_chars(cursor_, end, static_cast<double>(v), std::chars_format::general, 6).ptr;
}

void ObjWriter::putIndex(std::uint64_t i) { cursor_ = std::to_chars(cursor_, buffer_.data() + buffer_.size(), i).ptr; }

void ObjWriter::comment(std::string_view text) {
    if (flavor_ != ObjFlavor::Swept) return;
    put("# ");
    put(printableText(text));  // one line, whatever the text holds
    put("\n");
}

void ObjWriter::write(const Mesh& mesh, std::string_view name) {
    const bool course = flavor_ == ObjFlavor::Mit6837;
    if (!name.empty()) {
        put("o ");
        put(printableText(name));  // no newline, NUL or control character in the line
        put("\n");
    }
    // Short literals go in with single-byte stores; every line is shorter
    // than kLineMax, so one reserveLine() per line suffices.
    auto vec3 = [&](const char* tag, std::size_t tagLength, const glm::vec3& v) {
        reserveLine();
        std::memcpy(cursor_, tag, tagLength);
        cursor_ += tagLength;
        putFloat(v.x);
        *cursor_++ = ' ';
        putFloat(v.y);
        *cursor_++ = ' ';
        putFloat(v.z);
        *cursor_++ = '\n';
    };
    for (const auto& p : mesh.positions) course ? vec3("v  ", 3, p) : vec3("v ", 2, p);
    if (course) {
        for (const auto& n : mesh.normals) vec3("vn ", 3, n);
        // The course writes a single dummy texture coordinate per file.
        put("vt  0 0 0\n");
    } else {
        for (const auto& t : mesh.uvs) {
            reserveLine();
            std::memcpy(cursor_, "vt ", 3);
            cursor_ += 3;
            putFloat(t.x);
            *cursor_++ = ' ';
            putFloat(t.y);
            *cursor_++ = '\n';
        }
        for (const auto& n : mesh.normals) vec3("vn ", 3, n);
    }

    const bool uvs = !course && !mesh.uvs.empty();
    const std::uint64_t courseUv = uvBase_ + 1;
    for (std::size_t f = 0; f < mesh.triangleCount(); ++f) {
        reserveLine();
        *cursor_++ = 'f';
        if (course) *cursor_++ = ' ';
        for (std::size_t k = 0; k < 3; ++k) {
            const std::size_t c = 3 * f + k;
            *cursor_++ = ' ';
            putIndex(vertexBase_ + mesh.indices[c] + 1);
            *cursor_++ = '/';
            if (course)
                putIndex(courseUv);
            else if (uvs)
                putIndex(uvBase_ + mesh.uvIndex(c) + 1);
            *cursor_++ = '/';
            putIndex(normalBase_ + mesh.normalIndex(c) + 1);
        }
        if (course) *cursor_++ = ' ';
        *cursor_++ = '\n';
    }
    vertexBase_ += mesh.positions.size();
    normalBase_ += mesh.normals.size();
    uvBase_ += course ? 1 : mesh.uvs.size();
}

}  // namespace swept
