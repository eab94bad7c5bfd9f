#pragma once
// The bench programs' one way of failing: a refused step ends the program with its code and
// message, since a figure measured past it would mean nothing.
#include <cstdio>
#include <cstdlib>
#include <utility>

#include "common/result.hpp"

namespace armd::bench {

template <typename T>
T must(Result<T> r, const char* what) {
    if (!r.ok()) {
        std::fprintf(stderr, "%s: %s: %s\n", what, r.error().code.c_str(), r.error().message.c_str());
        std::exit(1);
    }
    return std::move(r.value());
}

}  // namespace armd::bench
