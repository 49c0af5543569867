// Random numbers, direction sampling and the row-parallel loop shared by the offline renderers
// (the Virtual Light Stage baker, render/offline/light_stage.h, and the path tracer,
// render/offline/path_tracer.h). Deterministic: a stream is fixed by what it is for (seed,
// texel or pixel, sample), never by the thread that runs it.
#pragma once
#include <pmmintrin.h>
#include <xmmintrin.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <exception>
#include <functional>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

#include <glm/glm.hpp>

namespace eyetooth::sampling {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

// PCG32 (O'Neill 2014), one small generator per texel or pixel sample.
struct Rng {
  uint64_t state;
  explicit Rng(uint64_t s) : state(s * 6364136223846793005ULL + 1442695040888963407ULL) { next(); }
  uint32_t next() {
    const uint64_t old = state;
    state = old * 6364136223846793005ULL + 1442695040888963407ULL;
    const uint32_t x = uint32_t(((old >> 18u) ^ old) >> 27u), rot = uint32_t(old >> 59u);
    return (x >> rot) | (x << ((32u - rot) & 31u));
  }
  float uniform() { return float(next() >> 8) * (1.0f / 16777216.0f); }  // [0, 1)
  // Two or three draws in a fixed order, for samplers that take them as arguments. Writing
  // f(rng.uniform(), rng.uniform()) leaves the order to the compiler (GCC draws the last
  // argument first, clang the first), so a bake or a path-traced reference differed between
  // compilers. The order kept is GCC's, which made the shipped maps and the goldens: last first.
  struct Pair {
    float a, b;
  };
  struct Triple {
    float a, b, c;
  };
  Pair uniform2() {
    Pair p;
    p.b = uniform();
    p.a = uniform();
    return p;
  }
  Triple uniform3() {
    Triple t;
    t.c = uniform();
    t.b = uniform();
    t.a = uniform();
    return t;
  }
};

// SplitMix64's finaliser: decorrelates seeds built from indices.
inline uint64_t mix64(uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

// An orthonormal frame (t, b) around unit n.
template <class V>
inline void frame(const V& n, V& t, V& b) {
  using T = typename V::value_type;
  t = std::abs(n.x) < T(0.9) ? glm::normalize(glm::cross(n, V(1, 0, 0))) : glm::normalize(glm::cross(n, V(0, 1, 0)));
  b = glm::cross(n, t);
}

// Cosine-weighted direction around unit n (Malley: concentric disk lifted to the hemisphere);
// pdf = cos(theta) / pi.
template <class V>
inline V cosineDirection(const V& n, typename V::value_type u1, typename V::value_type u2) {
  using T = typename V::value_type;
  const T pi = T(kPi);
  const T a = T(2) * u1 - T(1), b = T(2) * u2 - T(1);
  T r, phi;
  if (a == T(0) && b == T(0)) {
    r = T(0);
    phi = T(0);
  } else if (std::abs(a) > std::abs(b)) {
    r = a;
    phi = (pi / T(4)) * (b / a);
  } else {
    r = b;
    phi = pi / T(2) - (pi / T(4)) * (a / b);
  }
  const T x = r * std::cos(phi), y = r * std::sin(phi), z = std::sqrt(std::max(T(0), T(1) - x * x - y * y));
  V t, bt;
  frame(n, t, bt);
  return glm::normalize(t * x + bt * y + n * z);
}

// Runs fn(row) for rows [0, rows) on `threads` threads (the caller is one of them), reporting
// progress from the caller between its rows. Each row's results depend only on the row.
// Returns false when *cancel was raised (rows left undone); rethrows the first exception.
template <class Fn>
bool parallelRows(int rows, int threads, const std::atomic<bool>* cancel, const Fn& fn,
                  const std::function<void(int done)>& report) {
  std::atomic<int> nextRow{0}, done{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex errorMutex;
  auto work = [&](bool caller) {
    // Denormals flushed (Embree's advice; also keeps the tails of profiles and lobes fast).
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    for (;;) {
      if (failed.load() || (cancel && cancel->load())) return;
      const int r = nextRow.fetch_add(1);
      if (r >= rows) return;
      try {
        fn(r);
      } catch (...) {
        std::lock_guard<std::mutex> lock(errorMutex);
        if (!error) error = std::current_exception();
        failed = true;
        return;
      }
      const int d = done.fetch_add(1) + 1;
      if (caller && report) report(d);
    }
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(work, false);
  work(true);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (cancel && cancel->load()) return false;
  if (report) report(done.load());
  return true;
}

}  // namespace eyetooth::sampling
