#pragma once
// Trigonometry that gives bitwise the same doubles on every machine and C library: libm's sin
// may differ in the last bit between implementations (and by CPU, e.g. FMA code paths), which
// would change generated poles and poses. Only +, -, *, / and floor.

#include <cmath>

namespace liondance {

inline constexpr double kDetPi = 3.14159265358979323846;

// Range reduction to [-pi/2, pi/2], then the Taylor series to x^19 (error < 1e-13).
inline double det_sin(double x) {
  const double two_pi = 2.0 * kDetPi;
  x -= two_pi * std::floor(x / two_pi + 0.5);  // [-pi, pi]
  if (x > 0.5 * kDetPi) x = kDetPi - x;
  if (x < -0.5 * kDetPi) x = -kDetPi - x;
  const double x2 = x * x;
  // Horner in x^2 over (-1)^k / (2k + 1)!, k = 9 down to 0.
  const double c[] = {1.0 / 355687428096000.0,
                      -1.0 / 1307674368000.0,
                      1.0 / 6227020800.0,
                      -1.0 / 39916800.0,
                      1.0 / 362880.0,
                      -1.0 / 5040.0,
                      1.0 / 120.0,
                      -1.0 / 6.0,
                      1.0};
  double p = -1.0 / 121645100408832000.0;
  for (double ci : c)
    p = p * x2 + ci;
  return p * x;
}

inline double det_cos(double x) {
  return det_sin(x + 0.5 * kDetPi);
}

}  // namespace liondance
