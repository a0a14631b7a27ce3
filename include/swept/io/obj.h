// Wavefront OBJ output.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "swept/mesh/mesh.h"

namespace swept {

/// The memory an ObjWriter's buffers occupy with the threads that
/// threadCount() gives now, for meshes of fewer than 10^7 vertices (longer
/// numbers make longer lines, and fill more of each buffer).
std::size_t objWriterBufferBytes() noexcept;

/// Which OBJ text to write.
enum class ObjFlavor {
    /// swept's: `o NAME` per mesh, `v`, `vt`, `vn`, `f v/t/n` with separate
    /// indices, numbers in the shortest form that reads back to the same float.
    Swept,
    /// The course reference's layout (reference README §5): `v  x y z`,
    /// `vn x y z`, one `vt  0 0 0`, `f  a/1/a b/1/b c/1/c ` with a trailing
    /// space, numbers with 6 significant digits like C++ iostreams.
    Mit6837,
};

/// Streams meshes into one OBJ text, numbering vertices across them.
/// Formats numbers with std::to_chars, a chunk of lines at a time, on as
/// many threads as threadCount() gives (math/parallel.h), and writes the
/// chunks in order, so writing is bounded by the stream, not by formatting.
/// The bytes are the same for any thread count.
class ObjWriter {
public:
    ObjWriter(std::ostream& out, ObjFlavor flavor);
    ObjWriter(const ObjWriter&) = delete;
    ObjWriter& operator=(const ObjWriter&) = delete;
    ~ObjWriter();

    /// A `# text` line (swept flavor only; the course writes none); the
    /// text as printableText() shows it (printable.h), so always one line.
    void comment(std::string_view text);
    /// Appends a mesh; a non-empty name starts an `o NAME` object, NAME as
    /// printableText() shows it: control characters, NUL and invalid UTF-8
    /// as \xNN, a backslash as \\.
    void write(const Mesh& mesh, std::string_view name = {});
    /// Writes out what is buffered; false if the stream failed.
    bool finish();

private:
    /// Makes room for one line of at most kLineMax bytes.
    void reserveLine();
    void flush();
    void put(std::string_view s);

    std::ostream& out_;
    ObjFlavor flavor_;
    std::vector<char> buffer_;
    char* cursor_ = nullptr;  ///< next free byte of buffer_
    std::uint64_t vertexBase_ = 0, normalBase_ = 0, uvBase_ = 0;
};

}  // namespace swept
