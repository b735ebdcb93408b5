#include "lfb/core/random.hpp"

namespace lfb {

const CounterRng::ZigguratTables& CounterRng::ziggurat_tables() {
  // Marsaglia & Tsang (2000), zigset for the normal density with 128 layers.
  static const ZigguratTables tables = [] {
    ZigguratTables t{};
    const double m1 = 2147483648.0;  // 2^31
    const double vn = 9.91256303526217e-3;
    double dn = 3.442619855899, tn = dn;
    const double q = vn / std::exp(-0.5 * dn * dn);
    t.k[0] = static_cast<std::uint32_t>((dn / q) * m1);
    t.k[1] = 0;
    t.w[0] = q / m1;
    t.w[127] = dn / m1;
    t.f[0] = 1.0;
    t.f[127] = std::exp(-0.5 * dn * dn);
    for (int i = 126; i >= 1; --i) {
      dn = std::sqrt(-2.0 * std::log(vn / dn + std::exp(-0.5 * dn * dn)));
      t.k[i + 1] = static_cast<std::uint32_t>((dn / tn) * m1);
      tn = dn;
      t.f[i] = std::exp(-0.5 * dn * dn);
      t.w[i] = dn / m1;
    }
    return t;
  }();
  return tables;
}

double CounterRng::normal_tail(std::int32_t hz, std::uint32_t iz) {
  // The rare draws outside a layer's rectangle: the base strip's tail, or a wedge test.
  constexpr double r = 3.442620;
  const ZigguratTables& t = ziggurat_tables();
  for (;;) {
    const double x = hz * t.w[iz];
    if (iz == 0) {
      double tail = 0.0, y = 0.0;
      do {
        tail = -std::log(uniform()) / r;
        y = -std::log(uniform());
      } while (y + y < tail * tail);
      return hz > 0 ? r + tail : -r - tail;
    }
    if (t.f[iz] + uniform() * (t.f[iz - 1] - t.f[iz]) < std::exp(-0.5 * x * x)) return x;
    hz = static_cast<std::int32_t>(next_u32());
    iz = static_cast<std::uint32_t>(hz) & 127u;
    if (static_cast<std::uint32_t>(hz < 0 ? -static_cast<std::int64_t>(hz) : hz) < t.k[iz])
      return hz * t.w[iz];
  }
}

}  // namespace lfb
