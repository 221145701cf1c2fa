#include "render/hair_bsdf.h"

#include <algorithm>
#include <cmath>

namespace liondance::render {

namespace {

float safe_sqrt(float x) {
  return std::sqrt(std::max(0.0f, x));
}
float safe_asin(float x) {
  return std::asin(std::clamp(x, -1.0f, 1.0f));
}
RGB exp(RGB c) {
  return {std::exp(c.r), std::exp(c.g), std::exp(c.b)};
}

float logistic(float x, float s) {
  x = std::abs(x);
  const float e = std::exp(-x / s);
  return e / (s * (1 + e) * (1 + e));
}
float logistic_cdf(float x, float s) {
  return 1 / (1 + std::exp(-x / s));
}

}  // namespace

RGB hair_sigma_a_from_melanin(float eumelanin, float pheomelanin) {
  // Absorption per unit concentration, reduced to RGB (the values pbrt-v4 uses).
  const RGB eu(0.419f, 0.697f, 1.37f), pheo(0.187f, 0.4f, 1.05f);
  return eu * std::max(0.0f, eumelanin) + pheo * std::max(0.0f, pheomelanin);
}

namespace {

// Chiang et al.'s fit of the multiple-scattered colour c of a fur patch against sigma_a,
// sigma_a = (ln c / d(beta_n))^2.
float colour_fit_denominator(float beta_n) {
  const float b = std::clamp(beta_n, 0.0f, 1.0f);
  const float b2 = b * b, b3 = b2 * b, b4 = b3 * b, b5 = b4 * b;
  return 5.969f - 0.215f * b + 2.532f * b2 - 10.73f * b3 + 5.574f * b4 + 0.245f * b5;
}

}  // namespace

RGB hair_colour_from_sigma_a(RGB sigma_a, float beta_n) {
  const float d = colour_fit_denominator(beta_n);
  const auto channel = [&](float s) { return std::exp(-std::sqrt(std::max(0.0f, s)) * d); };
  return {channel(sigma_a.r), channel(sigma_a.g), channel(sigma_a.b)};
}

RGB hair_sigma_a_from_colour(RGB colour, float beta_n) {
  const float d = colour_fit_denominator(beta_n);
  const auto channel = [&](float c) {
    const float l = std::log(std::clamp(c, 1e-4f, 1.0f)) / d;
    return l * l;
  };
  return {channel(colour.r), channel(colour.g), channel(colour.b)};
}

namespace hair {

float bessel_i0(float x) {
  // Power series sum (x^2 / 4)^i / (i!)^2, summed until the terms fall below float precision
  // (at most ~30 terms for the x <= 12 it is used at).
  const float q = x * x / 4;
  float sum = 1, term = 1;
  for (int i = 1; i < 64; ++i) {
    term *= q / float(i * i);
    sum += term;
    if (term < sum * 3e-8f) break;
  }
  return sum;
}

float log_bessel_i0(float x) {
  if (x <= 12) return std::log(bessel_i0(x));
  // Asymptotic expansion: I0(x) ~ e^x / sqrt(2 pi x) (1 + 1 / (8x) + 9 / (128 x^2)).
  return x - 0.5f * std::log(2 * kPi * x) + std::log1p(1 / (8 * x) + 9 / (128 * x * x));
}

float mp(float cos_theta_i, float cos_theta_o, float sin_theta_i, float sin_theta_o, float v) {
  const float a = cos_theta_i * cos_theta_o / v, b = sin_theta_i * sin_theta_o / v;
  // d'Eon et al.: csch(1/v) / (2v) e^-b I0(a). For small v, 2v sinh(1/v) ~ v e^(1/v) and the
  // product is formed in logs, where e^(1/v) and I0(a) alone would overflow.
  if (v <= 0.1f) return std::exp(log_bessel_i0(a) - b - 1 / v - std::log(v));
  return std::exp(-b) * bessel_i0(a) / (2 * v * std::sinh(1 / v));
}

float trimmed_logistic(float x, float s) {
  return logistic(x, s) / (logistic_cdf(kPi, s) - logistic_cdf(-kPi, s));
}

float sample_trimmed_logistic(float u, float s) {
  const float lo = logistic_cdf(-kPi, s);
  const float k = logistic_cdf(kPi, s) - lo;
  const float x = -s * std::log(1 / (u * k + lo) - 1);
  return std::clamp(x, -kPi, kPi);
}

float fresnel_dielectric(float cos_theta_i, float eta) {
  cos_theta_i = std::clamp(cos_theta_i, 0.0f, 1.0f);
  const float sin2_t = (1 - cos_theta_i * cos_theta_i) / (eta * eta);
  if (sin2_t >= 1) return 1;
  const float cos_t = safe_sqrt(1 - sin2_t);
  const float parallel = (eta * cos_theta_i - cos_t) / (eta * cos_theta_i + cos_t);
  const float perpendicular = (cos_theta_i - eta * cos_t) / (cos_theta_i + eta * cos_t);
  return 0.5f * (parallel * parallel + perpendicular * perpendicular);
}

}  // namespace hair

HairBsdf::HairBsdf(const HairParams& p)
    : h_(std::clamp(p.h, -1.0f, 1.0f)), eta_(p.eta), sigma_a_(p.sigma_a) {
  // Chiang et al.'s mapping of roughness to the lobes' variance and the logistic's scale, fitted
  // so that the roughnesses look perceptually uniform.
  const float bm = std::clamp(p.beta_m, 0.0f, 1.0f), bn = std::clamp(p.beta_n, 0.0f, 1.0f);
  const float root_v = 0.726f * bm + 0.812f * bm * bm + 3.7f * std::pow(bm, 20.0f);
  // A floor keeps Mp finite for beta_m = 0 (a mirror-like fibre).
  v_[0] = std::max(root_v * root_v, 1e-4f);
  v_[1] = 0.25f * v_[0];  // TT is narrower, TRT wider (Marschner et al.)
  v_[2] = 4 * v_[0];
  v_[3] = v_[2];
  const float sqrt_pi_over_8 = 0.626657069f;
  s_ = std::max(sqrt_pi_over_8 * (0.265f * bn + 1.194f * bn * bn + 5.372f * std::pow(bn, 22.0f)),
                1e-3f);
  alpha_ = p.alpha_degrees * (kPi / 180);
}

float HairBsdf::phi(int p, float gamma_o, float gamma_t) const {
  return 2 * float(p) * gamma_t - 2 * gamma_o + float(p) * kPi;
}

HairBsdf::Outgoing HairBsdf::outgoing(Vec3 wo) const {
  Outgoing o;
  o.sin_theta_o = std::clamp(wo.x, -1.0f, 1.0f);
  o.cos_theta_o = safe_sqrt(1 - o.sin_theta_o * o.sin_theta_o);
  o.phi_o = std::atan2(wo.z, wo.y);
  o.gamma_o = safe_asin(h_);

  // Refraction into the fibre: the longitudinal angle by Snell, the azimuthal one with the
  // Bravais index eta' for the projected ray
  const float sin_theta_t = o.sin_theta_o / eta_;
  const float cos_theta_t = safe_sqrt(1 - sin_theta_t * sin_theta_t);
  const float eta_p =
      safe_sqrt(eta_ * eta_ - o.sin_theta_o * o.sin_theta_o) / std::max(o.cos_theta_o, 1e-6f);
  const float sin_gamma_t = h_ / eta_p;
  const float cos_gamma_t = safe_sqrt(1 - sin_gamma_t * sin_gamma_t);
  o.gamma_t = safe_asin(sin_gamma_t);

  // Attenuation: Fresnel at each interface, absorption over each chord of length 2 cos gamma_t
  // (in fibre radii, along the refracted ray's projection)
  const RGB t = exp(sigma_a_ * (-2 * cos_gamma_t / std::max(cos_theta_t, 1e-6f)));
  const float f = hair::fresnel_dielectric(o.cos_theta_o * safe_sqrt(1 - h_ * h_), eta_);
  o.ap.a[0] = RGB(f);
  o.ap.a[1] = t * ((1 - f) * (1 - f));
  for (int p = 2; p < kPMax; ++p)
    o.ap.a[p] = o.ap.a[p - 1] * t * f;
  // The residual: the geometric series of every longer path
  const RGB tf = t * f;
  const auto series = [](float a, float r) { return r < 1 ? a * r / (1 - r) : 0.0f; };
  const RGB& last = o.ap.a[kPMax - 1];
  o.ap.a[kPMax] = {series(last.r, tf.r), series(last.g, tf.g), series(last.b, tf.b)};
  float total = 0;
  for (const RGB& a : o.ap.a)
    total += a.average();
  for (int p = 0; p <= kPMax; ++p)
    o.ap_pdf[p] = total > 0 ? o.ap.a[p].average() / total : 0;

  // Cuticle scales tilt R towards the root by 2 alpha, TT and TRT towards the tip by alpha and
  // 4 alpha
  const float theta_o = std::asin(o.sin_theta_o);
  const float shift[kPMax] = {-2 * alpha_, alpha_, 4 * alpha_};
  for (int p = 0; p < kPMax; ++p) {
    o.sin_theta_op[p] = std::sin(theta_o + shift[p]);
    o.cos_theta_op[p] = std::abs(std::cos(theta_o + shift[p]));
  }
  return o;
}

void HairBsdf::evaluate(const Outgoing& o, Vec3 wi, RGB* f, float* pdf) const {
  const float sin_theta_i = std::clamp(wi.x, -1.0f, 1.0f);
  const float cos_theta_i = safe_sqrt(1 - sin_theta_i * sin_theta_i);
  const float dphi = std::atan2(wi.z, wi.y) - o.phi_o;
  RGB sum(0.0f);
  float density = 0;
  for (int p = 0; p < kPMax; ++p) {
    const float np =
        hair::trimmed_logistic(std::remainder(dphi - phi(p, o.gamma_o, o.gamma_t), 2 * kPi), s_);
    const float mn =
        hair::mp(cos_theta_i, o.cos_theta_op[p], sin_theta_i, o.sin_theta_op[p], v_[p]) * np;
    sum += o.ap.a[p] * mn;
    density += o.ap_pdf[p] * mn;
  }
  const float residual =
      hair::mp(cos_theta_i, o.cos_theta_o, sin_theta_i, o.sin_theta_o, v_[kPMax]) / (2 * kPi);
  *f = sum + o.ap.a[kPMax] * residual;
  *pdf = density + o.ap_pdf[kPMax] * residual;
}

RGB HairBsdf::eval(Vec3 wo, Vec3 wi, float* pdf) const {
  RGB f;
  float density;
  evaluate(outgoing(wo), wi, &f, &density);
  if (pdf) *pdf = density;
  return f;
}

float HairBsdf::pdf(Vec3 wo, Vec3 wi) const {
  float density;
  eval(wo, wi, &density);
  return density;
}

bool HairBsdf::sample(Vec3 wo, float u_lobe, Vec2 u, HairSample* out) const {
  const Outgoing o = outgoing(wo);

  // Choose a lobe by its share of the attenuation, then reuse u_lobe within it
  int p = 0;
  float lo = 0;
  while (p < kPMax && u_lobe >= lo + o.ap_pdf[p]) {
    lo += o.ap_pdf[p];
    ++p;
  }
  if (!(o.ap_pdf[p] > 0)) return false;
  const float u_phi = std::clamp((u_lobe - lo) / o.ap_pdf[p], 0.0f, 0x1.fffffep-1f);

  // Sample Mp: theta_i on a cone about the lobe's mirror direction (d'Eon's sampling)
  const float sin_op = p < kPMax ? o.sin_theta_op[p] : o.sin_theta_o;
  const float cos_op = p < kPMax ? o.cos_theta_op[p] : o.cos_theta_o;
  const float v = v_[p];
  const float u0 = std::max(u.x, 1e-5f);
  const float cos_theta = 1 + v * std::log(u0 + (1 - u0) * std::exp(-2 / v));
  const float sin_theta = safe_sqrt(1 - cos_theta * cos_theta);
  const float cos_phi = std::cos(2 * kPi * u.y);
  const float sin_theta_i =
      std::clamp(-cos_theta * sin_op + sin_theta * cos_phi * cos_op, -1.0f, 1.0f);
  const float cos_theta_i = safe_sqrt(1 - sin_theta_i * sin_theta_i);

  // Sample Np: the azimuth about the lobe's exit direction Phi(p), uniform for the residual
  const float dphi = p < kPMax
                         ? phi(p, o.gamma_o, o.gamma_t) + hair::sample_trimmed_logistic(u_phi, s_)
                         : 2 * kPi * u_phi;
  const float phi_i = o.phi_o + dphi;
  out->wi = {sin_theta_i, cos_theta_i * std::cos(phi_i), cos_theta_i * std::sin(phi_i)};
  evaluate(o, out->wi, &out->f, &out->pdf);
  return out->pdf > 0 && std::isfinite(out->pdf);
}

}  // namespace liondance::render
