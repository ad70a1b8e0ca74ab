#include "sensor_output.h"

#include "counter_noise.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace convoy_sim
{
namespace detail
{
namespace
{
/// The reference's clampRound: static_cast<uint8_t>(std::min(255.f, std::max(0.f, x)) + 0.5f).
inline std::uint32_t quantise(float x)
{
  return static_cast<std::uint32_t>(std::min(255.f, std::max(0.f, x)) + 0.5f);
}
inline std::uint32_t rgba(std::uint32_t r, std::uint32_t g, std::uint32_t b)
{
  return r | g << 8 | b << 16 | 0xFF000000u;
}

/// Pixels [a, e) of one row: planes r, g, b (indexed by column), noise rows nr, ng, nb or null.
void writeSpan(const float* r, const float* g, const float* b, const float* nr, const float* ng, const float* nb,
               float gain, int a, int e, std::uint8_t* out)
{
  int u = a;
#if defined(__SSE2__) && defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  // 4 pixels at a time; maxps(x, 0) and minps(y, 255) are std::max(0.f, x) and std::min(255.f, y)
  // operand for operand (NaN -> 0), cvttps the truncating conversion: the same bytes as below.
  const __m128 k_gain = _mm_set1_ps(gain), k_zero = _mm_setzero_ps(), k_255 = _mm_set1_ps(255.f),
               k_half = _mm_set1_ps(0.5f);
  const __m128i k_alpha = _mm_set1_epi32(static_cast<int>(0xFF000000u));
  auto q = [&](__m128 x) { return _mm_cvttps_epi32(_mm_add_ps(_mm_min_ps(_mm_max_ps(x, k_zero), k_255), k_half)); };
  for (; u + 4 <= e; u += 4)
  {
    __m128 vr = _mm_mul_ps(_mm_loadu_ps(r + u), k_gain);
    __m128 vg = _mm_mul_ps(_mm_loadu_ps(g + u), k_gain);
    __m128 vb = _mm_mul_ps(_mm_loadu_ps(b + u), k_gain);
    if (nr)
    {
      vr = _mm_add_ps(vr, _mm_loadu_ps(nr + u));
      vg = _mm_add_ps(vg, _mm_loadu_ps(ng + u));
      vb = _mm_add_ps(vb, _mm_loadu_ps(nb + u));
    }
    const __m128i px = _mm_or_si128(_mm_or_si128(q(vr), _mm_slli_epi32(q(vg), 8)),
                                    _mm_or_si128(_mm_slli_epi32(q(vb), 16), k_alpha));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 4 * u), px);
  }
#endif
  for (; u < e; ++u)
  {
    std::uint32_t px;
    if (nr)
      px = rgba(quantise(r[u] * gain + nr[u]), quantise(g[u] * gain + ng[u]), quantise(b[u] * gain + nb[u]));
    else
      px = rgba(quantise(r[u] * gain), quantise(g[u] * gain), quantise(b[u] * gain));
    out[4 * u] = static_cast<std::uint8_t>(px);
    out[4 * u + 1] = static_cast<std::uint8_t>(px >> 8);
    out[4 * u + 2] = static_cast<std::uint8_t>(px >> 16);
    out[4 * u + 3] = static_cast<std::uint8_t>(px >> 24);
  }
}
}  // namespace

SensorOutput::SensorOutput(int width)
  : sig_r_(width)
  , sig_g_(width)
  , sig_b_(width)
  , tmp_(width)
  , noise_r_(width)
  , noise_g_(width)
  , noise_b_(width)
  , scaled_table_(65536)
{
  gaussTable();  // build the table now, not in the first frame
}

void SensorOutput::beginEffects(const SensorEffects& fx, double gain, double noise_std, std::uint64_t seed,
                                std::uint64_t frame_index)
{
  begin(gain, noise_std, seed, frame_index);
  effects_ = true;
  for (int c = 0; c < 3; ++c)
    channel_gain_[c] = static_cast<float>(gain * fx.white_balance[c]);
  const double read = fx.analog_gain * noise_std;
  read_var_ = static_cast<float>(read * read);
  shot_k_ = static_cast<float>(fx.analog_gain * fx.shot_noise);
  const float sigma = static_cast<float>(read);
  if (shot_k_ == 0.f && sigma > 0.f && sigma != table_sigma_)
  {
    // read noise only: one sigma for every pixel, premultiplied into the table as the ideal sensor does
    const float* table = gaussTable();
    for (std::size_t i = 0; i < scaled_table_.size(); ++i)
      scaled_table_[i] = sigma * table[i];
    table_sigma_ = sigma;
  }
  analog_ = &analog_cache_.gaussian(fx.analog_bandwidth_px);
}

std::array<double, 3> SensorOutput::meteredMean() const
{
  if (meter_count_ == 0)
    return { 0.0, 0.0, 0.0 };
  return { meter_sum_[0] / meter_count_, meter_sum_[1] / meter_count_, meter_sum_[2] / meter_count_ };
}

void SensorOutput::exposeSpanEffects(int v, const float* r, const float* g, const float* b, int a, int e,
                                     std::uint8_t* out)
{
  const int W = static_cast<int>(sig_r_.size());
  if (!analog_->identity() && (a != 0 || e != W))
    throw std::logic_error("SensorOutput: the analog low-pass needs whole rows");
  float* sr = sig_r_.data();
  float* sg = sig_g_.data();
  float* sb = sig_b_.data();
  const float gr = channel_gain_[0], gg = channel_gain_[1], gb = channel_gain_[2];
  for (int u = a; u < e; ++u)
  {
    sr[u] = r[u] * gr;
    sg[u] = g[u] * gg;
    sb[u] = b[u] * gb;
  }
  if ((v & 3) == 0)
  {
    for (int u = (a + 3) & ~3; u < e; u += 4)
    {
      meter_sum_[0] += sr[u];
      meter_sum_[1] += sg[u];
      meter_sum_[2] += sb[u];
      ++meter_count_;
    }
  }
  if (shot_k_ == 0.f && read_var_ > 0.f)
  {
    const float* table = scaled_table_.data();
    const std::uint64_t row_key = noiseRowKey(frame_key_, v);
    for (int u = a; u < e; ++u)
    {
      const std::uint64_t bits = noisePixelBits(row_key, u);
      sr[u] += table[bits & 0xFFFFu];
      sg[u] += table[(bits >> 16) & 0xFFFFu];
      sb[u] += table[(bits >> 32) & 0xFFFFu];
    }
  }
  else if (shot_k_ > 0.f)
  {
    // unit normal draws of the same counter-based stream as the ideal sensor, scaled per pixel
    const float* table = gaussTable();
    const std::uint64_t row_key = noiseRowKey(frame_key_, v);
    float* nr = noise_r_.data();
    float* ng = noise_g_.data();
    float* nb = noise_b_.data();
    for (int u = a; u < e; ++u)
    {
      const std::uint64_t bits = noisePixelBits(row_key, u);
      nr[u] = table[bits & 0xFFFFu];
      ng[u] = table[(bits >> 16) & 0xFFFFu];
      nb[u] = table[(bits >> 32) & 0xFFFFu];
    }
    int u = a;
#if defined(__SSE2__)
    const __m128 k_var = _mm_set1_ps(read_var_), k_shot = _mm_set1_ps(shot_k_), k_zero = _mm_setzero_ps();
    auto add = [&](float* s, const float* n, int i) {
      const __m128 x = _mm_loadu_ps(s + i);
      const __m128 sd = _mm_sqrt_ps(_mm_add_ps(k_var, _mm_mul_ps(k_shot, _mm_max_ps(x, k_zero))));
      _mm_storeu_ps(s + i, _mm_add_ps(x, _mm_mul_ps(_mm_loadu_ps(n + i), sd)));
    };
    for (; u + 4 <= e; u += 4)
    {
      add(sr, nr, u);
      add(sg, ng, u);
      add(sb, nb, u);
    }
#endif
    for (; u < e; ++u)
    {
      sr[u] += nr[u] * std::sqrt(read_var_ + shot_k_ * std::max(sr[u], 0.f));
      sg[u] += ng[u] * std::sqrt(read_var_ + shot_k_ * std::max(sg[u], 0.f));
      sb[u] += nb[u] * std::sqrt(read_var_ + shot_k_ * std::max(sb[u], 0.f));
    }
  }
  if (!analog_->identity())
  {
    // the analog video signal's bandwidth: a low-pass along the row, noise included
    for (float* s : { sr, sg, sb })
    {
      convolveRow(s, tmp_.data(), W, *analog_);
      std::copy(tmp_.begin(), tmp_.end(), s);
    }
  }
  writeSpan(sr, sg, sb, nullptr, nullptr, nullptr, 1.f, a, e, out);
}

void SensorOutput::begin(double gain, double noise_std, std::uint64_t seed, std::uint64_t frame_index)
{
  effects_ = false;
  meter_sum_[0] = meter_sum_[1] = meter_sum_[2] = 0.0;
  meter_count_ = 0;
  gain_ = static_cast<float>(gain);
  sigma_ = static_cast<float>(noise_std);
  if (sigma_ > 0.f && sigma_ != table_sigma_)
  {
    // sigma * n per table entry: the product the reference forms per pixel
    const float* table = gaussTable();
    for (std::size_t i = 0; i < scaled_table_.size(); ++i)
      scaled_table_[i] = sigma_ * table[i];
    table_sigma_ = sigma_;
  }
  frame_key_ = noiseFrameKey(seed, frame_index);
}

void SensorOutput::exposeSpan(int v, const float* r, const float* g, const float* b, int a, int e, std::uint8_t* out)
{
  if (e <= a)
    return;
  if (effects_)
  {
    exposeSpanEffects(v, r, g, b, a, e, out);
    return;
  }
  if (!(sigma_ > 0.f))
  {
    writeSpan(r, g, b, nullptr, nullptr, nullptr, gain_, a, e, out);
    return;
  }
  // counter-based: the noise of pixel (u, v) depends only on (seed, frame, v, u)
  const float* table = scaled_table_.data();
  const std::uint64_t row_key = noiseRowKey(frame_key_, v);
  float* nr = noise_r_.data();
  float* ng = noise_g_.data();
  float* nb = noise_b_.data();
  for (int u = a; u < e; ++u)
  {
    const std::uint64_t bits = noisePixelBits(row_key, u);
    nr[u] = table[bits & 0xFFFFu];
    ng[u] = table[(bits >> 16) & 0xFFFFu];
    nb[u] = table[(bits >> 32) & 0xFFFFu];
  }
  writeSpan(r, g, b, nr, ng, nb, gain_, a, e, out);
}

void SensorOutput::expose(const RadianceLayer& back, const RadianceLayer& front, const PixelRect& fr, double gain,
                          double noise_std, std::uint64_t seed, std::uint64_t frame_index, std::uint8_t* data,
                          std::size_t step)
{
  begin(gain, noise_std, seed, frame_index);
  exposeLayers(back, front, fr, data, step);
}

void SensorOutput::exposeLayers(const RadianceLayer& back, const RadianceLayer& front, const PixelRect& fr,
                                std::uint8_t* data, std::size_t step)
{
  const int W = back.width, H = back.height;
  for (int v = 0; v < H; ++v)
  {
    std::uint8_t* out = data + static_cast<std::size_t>(v) * step;
    const std::size_t row = static_cast<std::size_t>(v) * W;
    auto span = [&](const RadianceLayer& L, int a, int e) {
      exposeSpan(v, L.r.data() + row, L.g.data() + row, L.b.data() + row, a, e, out);
    };
    if (fr.empty() || v < fr.v0 || v > fr.v1)
      span(back, 0, W);
    else
    {
      span(back, 0, fr.u0);
      span(front, fr.u0, fr.u1 + 1);
      span(back, fr.u1 + 1, W);
    }
  }
}

}  // namespace detail
}  // namespace convoy_sim
