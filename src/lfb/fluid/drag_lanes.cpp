// DiFeliceDrag::force_lanes in a file of its own: the declarations below let GCC call glibc's
// vector exp and log10 (libmvec) from the `omp simd` loop, and nothing else here may pick them
// up. A loop that the compiler vectorizes with a scalar remainder would give a particle a drag
// that depends on where its block starts, i.e. on the thread count; this one always runs whole
// blocks of kLanes. glibc's <math.h> makes the same declarations, but only under -ffast-math.

#include <cmath>
#include <numbers>

#include "lfb/fluid/drag.hpp"

// Elsewhere (clang, another C library) the loop stays scalar: clang would warn that the simd
// loop it was asked for cannot be vectorized; each lane is computed on its own either way.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__GLIBC__)
extern "C" double exp(double) noexcept __attribute__((__simd__("notinbranch")));
extern "C" double log10(double) noexcept __attribute__((__simd__("notinbranch")));
#define LFB_LANES_SIMD _Pragma("omp simd")
#else
#define LFB_LANES_SIMD
#endif

namespace lfb {

void DiFeliceDrag::force_lanes(Lanes& l) const {
  const double rho = liquid_density_kg_m3, mu = viscosity_pa_s;
  LFB_LANES_SIMD
  for (std::size_t k = 0; k < kLanes; ++k) {
    // force(), lane by lane; a lane without slip (w = 0) computes with Re = 1 and its force is
    // 0 · w = 0. Arithmetic, not a branch: GCC moves the calls into a branch it cannot vectorize
    // if it is given a select (`moving ? re_lane : 1.0`, or one on the magnitude).
    const double wx = l.wx[k], wy = l.wy[k], wz = l.wz[k], d = l.diameter_m[k];
    const double w = std::sqrt(wx * wx + wy * wy + wz * wz);
    const double re_lane = rho * d * l.liquid_fraction[k] * w / mu;
    const double re = re_lane + (re_lane > 0.0 ? 0.0 : 1.0);
    const double a = 0.63 + 4.8 / std::sqrt(re);  // DallaValle
    const double cd = cd_factor * (a * a);
    const double lg = 1.5 - std::log10(re);
    const double chi = 3.7 - 0.65 * std::exp(-0.5 * lg * lg);
    const double magnitude = std::numbers::pi / 8.0 * cd * rho * d * d *
                             std::exp((2.0 - chi) * l.log_liquid_fraction[k]) * w;
    l.fx[k] = magnitude * wx;
    l.fy[k] = magnitude * wy;
    l.fz[k] = magnitude * wz;
  }
}

}  // namespace lfb
