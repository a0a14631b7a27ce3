#include "swept/io/obj.h"

#include <charconv>

namespace swept {

namespace {
constexpr std::size_t kBufferSize = std::size_t(1) << 20;
constexpr std::size_t kLineMax = 256;  // longest line put() between flush checks
}  // namespace

ObjWriter::ObjWriter(std::ostream& out, ObjFlavor flavor) : out_(out), flavor_(flavor) {
    buffer_.reserve(kBufferSize + kLineMax);
}

ObjWriter::~ObjWriter() { flush(); }

void ObjWriter::flush() {
    if (!buffer_.empty()) out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    buffer_.clear();
}

void ObjWriter::flushIfFull() {
    if (buffer_.size() >= kBufferSize) flush();
}

bool ObjWriter::finish() {
    flush();
    out_.flush();
    return static_cast<bool>(out_);
}

void ObjWriter::put(std::string_view s) { buffer_.append(s.data(), s.size()); }

void ObjWriter::putFloat(float v) {
    char buf[32];
    const auto r = flavor_ == ObjFlavor::Swept
                       ? std::to_chars(buf, buf + sizeof buf, v)
                       : std::to_chars(buf, buf + sizeof buf, static_cast<double>(v), std::chars_format::general, 6);
    buffer_.append(buf, r.ptr);
}

void ObjWriter::putIndex(std::uint64_t i) {
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, i);
    buffer_.append(buf, r.ptr);
}

void ObjWriter::comment(std::string_view text) {
    if (flavor_ != ObjFlavor::Swept) return;
    put("# ");
    put(text);
    put("\n");
}

void ObjWriter::write(const Mesh& mesh, std::string_view name) {
    const bool course = flavor_ == ObjFlavor::Mit6837;
    if (!name.empty()) {
        put("o ");
        put(name);
        put("\n");
    }
    auto vec3 = [&](const char* tag, const glm::vec3& v) {
        put(tag);
        putFloat(v.x);
        put(" ");
        putFloat(v.y);
        put(" ");
        putFloat(v.z);
        put("\n");
        flushIfFull();
    };
    for (const auto& p : mesh.positions) vec3(course ? "v  " : "v ", p);
    if (course) {
        for (const auto& n : mesh.normals) vec3("vn ", n);
        // The course writes a single dummy texture coordinate per file.
        put("vt  0 0 0\n");
    } else {
        for (const auto& t : mesh.uvs) {
            put("vt ");
            putFloat(t.x);
            put(" ");
            putFloat(t.y);
            put("\n");
            flushIfFull();
        }
        for (const auto& n : mesh.normals) vec3("vn ", n);
    }

    const bool uvs = !course && !mesh.uvs.empty();
    const std::uint64_t uvIndexBase = course ? uvBase_ + 1 : uvBase_;
    for (std::size_t f = 0; f < mesh.triangleCount(); ++f) {
        put(course ? "f  " : "f");
        for (std::size_t k = 0; k < 3; ++k) {
            const std::size_t c = 3 * f + k;
            if (!course) put(" ");
            putIndex(vertexBase_ + mesh.indices[c] + 1);
            put("/");
            if (course) putIndex(uvIndexBase);
            else if (uvs) putIndex(uvBase_ + mesh.uvIndex(c) + 1);
            put("/");
            putIndex(normalBase_ + mesh.normalIndex(c) + 1);
            if (course) put(" ");
        }
        put("\n");
        flushIfFull();
    }
    vertexBase_ += mesh.positions.size();
    normalBase_ += mesh.normals.size();
    uvBase_ += course ? 1 : mesh.uvs.size();
}

}  // namespace swept
