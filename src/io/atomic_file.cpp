#include "swept/io/atomic_file.h"

namespace swept {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
    if (const std::optional<std::size_t> index = set_.add(path_)) stream_ = set_.begin(*index);
}

bool AtomicFile::commit() {
    if (!stream_) return false;
    stream_ = nullptr;
    return set_.finish() && set_.commit();
}

}  // namespace swept
