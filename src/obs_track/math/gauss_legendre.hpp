#pragma once
// 4-point Gauss-Legendre quadrature on [a, b]. Used to integrate the unicycle's position
// over one sample with the input held: the integrand (v0 + a t) cos(psi0 + w t) is smooth,
// and with |w h| <= pi/4 * 0.2 the quadrature error is below 1e-16 m, i.e. exact in double
// precision, without the 1/w^2 cancellation of the closed form near w = 0.

#include <array>

namespace obs_track {

struct GaussLegendre4 {
  static constexpr std::array<double, 4> nodes{-0.8611363115940526, -0.3399810435848563,
                                               0.3399810435848563, 0.8611363115940526};
  static constexpr std::array<double, 4> weights{0.3478548451374538, 0.6521451548625461,
                                                 0.6521451548625461, 0.3478548451374538};

  // Sum of f(t_i) w_i over [a, b]; f returns any type with + and scalar *.
  template <class T, class F>
  static auto integrate(const T& a, const T& b, F&& f) {
    const T half = (b - a) * 0.5;
    const T mid = (b + a) * 0.5;
    using Result = decltype(f(a));
    Result sum = f(T(mid + half * nodes[0])) * weights[0];
    for (int i = 1; i < 4; ++i) sum += f(T(mid + half * nodes[i])) * weights[i];
    return Result(sum * half);
  }
};

}  // namespace obs_track
