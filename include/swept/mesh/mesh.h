// The indexed triangle mesh: the one structure that writers and the renderer consume.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace swept {

namespace detail {
/// Memory for a mesh's array: from the heap, or for large arrays (4 MiB and
/// more) mapped from the system on 2 MiB boundaries with transparent huge
/// pages asked for, so that a fresh array faults in 2 MiB at a time
/// instead of 4 KiB. Throws std::bad_alloc.
void* allocateMeshArray(std::size_t bytes);
void freeMeshArray(void* p, std::size_t bytes) noexcept;
}  // namespace detail

/// The allocator of a mesh's arrays. A new element is default-initialised,
/// not value-initialised: resize() leaves the new numbers unset instead of
/// writing zeros over them first. The builders write every element, on the
/// threads that then own that part of the array, so a fresh array's pages
/// are touched once, by those threads (math/parallel.h). Say
/// assign(n, value) or resize(n, value) where new elements need a value.
template <class T>
struct UninitializedAllocator {
    using value_type = T;
    template <class U>
    struct rebind {
        using other = UninitializedAllocator<U>;
    };
    UninitializedAllocator() noexcept = default;
    template <class U>
    UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}
    [[nodiscard]] T* allocate(std::size_t n) {
        if (n > SIZE_MAX / sizeof(T)) throw std::bad_alloc();
        return static_cast<T*>(detail::allocateMeshArray(n * sizeof(T)));
    }
    void deallocate(T* p, std::size_t n) noexcept { detail::freeMeshArray(p, n * sizeof(T)); }
    template <class U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
    template <class U>
    bool operator==(const UninitializedAllocator<U>&) const noexcept {
        return true;
    }
    template <class U>
    bool operator!=(const UninitializedAllocator<U>&) const noexcept {
        return false;
    }
};

/// The arrays of a mesh.
template <class T>
using MeshArray = std::vector<T, UninitializedAllocator<T>>;

/// An indexed triangle mesh with flat, GPU-ready arrays (the shape of
/// Manifold's MeshGL). `Real` is float for files and the GPU (`Mesh`) and
/// double where a test needs the full precision of the core (`Mesh64`).
///
/// Triangles are counter-clockwise seen from the side their normals point
/// to. Normals and texture coordinates may be indexed separately from the
/// positions, the way OBJ indexes them, so that a closed surface shares
/// one vertex along its seam (and stays watertight) while its uv jumps from
/// 1 back to 0 there, and a crease keeps one position with two normals.
/// Normal indices may also cover only the last triangles: a capped tube's
/// side takes its normals by position and its caps, whose rims share the
/// side's vertices, index normals of their own, without an index a corner
/// for the whole side.
template <class Real>
struct BasicMesh {
    using Vec3R = glm::vec<3, Real, glm::defaultp>;
    using Vec2R = glm::vec<2, Real, glm::defaultp>;

    MeshArray<Vec3R> positions;        ///< #V points
    MeshArray<std::uint32_t> indices;  ///< 3·#F indices into positions
    MeshArray<Vec3R> normals;          ///< #N unit normals
    /// Indices into normals of the last normalIndices.size() / 3 triangles'
    /// corners (a multiple of 3, at most 3·#F). The corners before them
    /// take the normal of their position: `indices` index normals there
    /// too. Empty: normals are per position (#N == #V) throughout.
    MeshArray<std::uint32_t> normalIndices;
    MeshArray<Vec2R> uvs;  ///< #T texture coordinates, may be empty
    /// 3·#F indices into uvs, or empty: then uvs (if any) are per position.
    MeshArray<std::uint32_t> uvIndices;

    [[nodiscard]] std::size_t vertexCount() const noexcept { return positions.size(); }
    [[nodiscard]] std::size_t triangleCount() const noexcept { return indices.size() / 3; }

    /// The first corner that normalIndices indexes (3·#F when it is empty).
    [[nodiscard]] std::size_t normalIndexStart() const noexcept { return indices.size() - normalIndices.size(); }
    /// Index into `normals` of triangle corner c (0 <= c < 3·#F).
    [[nodiscard]] std::uint32_t normalIndex(std::size_t c) const noexcept {
        const std::size_t start = normalIndexStart();
        return c < start ? indices[c] : normalIndices[c - start];
    }
    /// Index into `uvs` of triangle corner c; only meaningful when uvs exist.
    [[nodiscard]] std::uint32_t uvIndex(std::size_t c) const noexcept {
        return uvIndices.empty() ? indices[c] : uvIndices[c];
    }
    /// Bytes held by the arrays (what a memory budget counts).
    [[nodiscard]] std::size_t byteSize() const noexcept {
        return positions.size() * sizeof(Vec3R) + normals.size() * sizeof(Vec3R) + uvs.size() * sizeof(Vec2R) +
               (indices.size() + normalIndices.size() + uvIndices.size()) * sizeof(std::uint32_t);
    }
};

/// Gives every corner of `mesh` its own normal index (normalIndex(c) for
/// each c, unchanged), for code that rewrites corners one by one.
template <class Real>
void indexEveryNormal(BasicMesh<Real>& mesh) {
    const std::size_t start = mesh.normalIndexStart();
    if (start == 0) return;
    mesh.normalIndices.insert(mesh.normalIndices.begin(), mesh.indices.begin(),
                              mesh.indices.begin() + static_cast<std::ptrdiff_t>(start));
}

using Mesh = BasicMesh<float>;
using Mesh64 = BasicMesh<double>;

}  // namespace swept
