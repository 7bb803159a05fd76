// Work arrays of the time step that keep their capacity (issue 8: no allocation inside the
// step; docs/performance.md, "Allocations in the step").
//
// A std::vector resized within its capacity does not allocate. Sizes that fluctuate from step to
// step (neighbour pairs, PPE unknowns, matrix entries, contact candidates) still reach a new
// largest value now and then; growing by exactly that much would reallocate at each new maximum.
// These helpers reserve an eighth more (at least 16 entries more) whenever an array must grow,
// as NeighbourList does for its pairs, so that such an array stops reallocating once it has seen
// its largest size. They never shrink an array.
#pragma once

#include <cstddef>
#include <vector>

namespace fvp {

/// Capacity for at least n entries, n + max(n/8, 16) when the array must grow.
template <class T, class A> void reserveWithSlack(std::vector<T, A>& v, std::size_t n) {
    if (n > v.capacity())
        v.reserve(n + (n / 8 > 16 ? n / 8 : 16));
}

/// v.resize(n), growing with slack.
template <class T, class A> void resizeWithSlack(std::vector<T, A>& v, std::size_t n) {
    reserveWithSlack(v, n);
    v.resize(n);
}

/// v.assign(n, value), growing with slack.
template <class T, class A>
void assignWithSlack(std::vector<T, A>& v, std::size_t n, const T& value) {
    reserveWithSlack(v, n);
    v.assign(n, value);
}

/// v.assign(first, last) for random-access iterators, growing with slack.
template <class T, class A, class It>
void assignWithSlack(std::vector<T, A>& v, It first, It last) {
    reserveWithSlack(v, static_cast<std::size_t>(last - first));
    v.assign(first, last);
}

} // namespace fvp
