#pragma once

#include <cstdint>
#include <numeric>
#include <vector>

namespace kage::geometry {

/**
 * Union-find over dense ids with path halving. The smaller id wins a union, so roots are
 * stable and labellings deterministic. `reset` and `grow` keep the allocation, so a caller that
 * reuses one instance (the plane cutter, once per cut) does not churn the heap.
 */
struct DisjointSets {
    std::vector<std::uint32_t> parent;

    DisjointSets() = default;
    explicit DisjointSets(std::size_t n) { reset(n); }

    /** n singletons 0..n-1. */
    void reset(std::size_t n) {
        parent.resize(n);
        std::iota(parent.begin(), parent.end(), 0u);
    }
    /** Adds singletons up to n ids, keeping the existing sets. */
    void grow(std::size_t n) {
        for (std::size_t i = parent.size(); i < n; ++i)
            parent.push_back(static_cast<std::uint32_t>(i));
    }
    std::uint32_t find(std::uint32_t x) {
        while (parent[x] != x) {
            parent[x] = parent[parent[x]];
            x = parent[x];
        }
        return x;
    }
    /** Points every id straight at its root, in one pass: a root is the smallest id of its
     *  set and a parent is never larger than its child, so parents are final before their
     *  children (true when sets are joined only through unite, or by links to a smaller id).
     *  Afterwards parent[x] is x's set label (until the next unite). */
    void flatten() {
        std::uint32_t* p = parent.data();
        for (std::size_t i = 0; i < parent.size(); ++i)
            p[i] = p[p[i]];
    }
    void unite(std::uint32_t a, std::uint32_t b) {
        a = find(a);
        b = find(b);
        if (a == b) return;
        if (a < b)
            parent[b] = a;
        else
            parent[a] = b;
    }
};

} // namespace kage::geometry
