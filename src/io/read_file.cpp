#include "swept/io/read_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

namespace swept {

namespace {

std::string readBytes(std::istream& in) {
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

Expected<std::string, ReadError> readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return ReadError{"cannot read '" + path + "': " + std::strerror(errno), false};
    std::string text = readBytes(in);
    if (in.bad()) return ReadError{"cannot read '" + path + "': " + std::strerror(errno), true};
    return text;
}

Expected<std::string, ReadError> readAll(std::istream& in, const std::string& name) {
    std::string text = readBytes(in);
    if (in.bad()) return ReadError{"cannot read " + name, true};
    return text;
}

}  // namespace swept
